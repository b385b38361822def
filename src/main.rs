//! `kiteloop-web`: the egui app. Natively a window (`cargo run --bin kiteloop-web
//! ['#path.direction=up']`); on the web (Trunk, wasm32) it runs on the canvas
//! `#kiteloop_canvas` of index.html.

#[cfg(not(target_arch = "wasm32"))]
fn main() -> eframe::Result {
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("kiteloop — traction kite figure-eight simulator")
            .with_inner_size([1280.0, 720.0])
            .with_min_inner_size([360.0, 480.0]),
        ..Default::default()
    };
    eframe::run_native(
        "kiteloop",
        options,
        Box::new(|cc| Ok(Box::new(kiteloop::app::KiteApp::new(cc)))),
    )
}

#[cfg(target_arch = "wasm32")]
fn main() {
    use wasm_bindgen::JsCast as _;

    // eframe's runner installs a panic hook that logs to the console; ours chains onto it and
    // also shows the message on the page.
    let runner = eframe::WebRunner::new();
    kiteloop::app::install_panic_hook();

    wasm_bindgen_futures::spawn_local(async move {
        let canvas = web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.get_element_by_id("kiteloop_canvas"))
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok());
        let Some(canvas) = canvas else {
            kiteloop::app::show_fatal("The page has no <canvas id=\"kiteloop_canvas\">.");
            return;
        };
        // egui anti-aliases its shapes itself (feathering), so multisampling only costs time —
        // a lot of it under software WebGL (headless Chromium's SwiftShader). The first
        // getContext call fixes a canvas's attributes: ask for WebGL2 without MSAA, depth or
        // stencil before eframe asks (it then gets this same context).
        let attrs = js_sys::Object::new();
        for (k, v) in [("antialias", false), ("depth", false), ("stencil", false)] {
            let _ = js_sys::Reflect::set(&attrs, &k.into(), &v.into());
        }
        let _ = canvas.get_context_with_context_options("webgl2", &attrs);
        let options = eframe::WebOptions {
            // No banding to hide in this flat UI; saves per-pixel work.
            dithering: false,
            ..Default::default()
        };
        let started = runner
            .start(
                canvas,
                options,
                Box::new(|cc| {
                    cc.egui_ctx
                        .set_fonts(kiteloop::app::shell::fonts::web_fonts());
                    Ok(Box::new(kiteloop::app::KiteApp::new(cc)))
                }),
            )
            .await;
        if let Err(e) = started {
            let msg = format!("kiteloop could not start (WebGL unavailable?): {e:?}");
            web_sys::console::error_1(&msg.clone().into());
            kiteloop::app::show_fatal(&msg);
        }
    });
}
