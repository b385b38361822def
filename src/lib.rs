pub mod sim;

#[cfg(feature = "gui")]
pub mod app;
