//! The app's formats: the permalink (the URL hash) and the files it writes and reads.

pub mod class_log;
pub mod classroom;
pub mod export;
pub mod permalink;
mod png;
