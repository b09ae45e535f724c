//! Logging through the importer's callback, with the importer's environment pointer.

use std::ffi::{CString, c_void};

use super::types::{Status, fmi2CallbackLogger, fmi3LogMessageCallback};

/// The log categories declared in every modelDescription.xml.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    Events = 0,
    StatusWarning = 1,
    StatusError = 2,
    All = 3,
}

/// (category, name, description) as written into the XML.
pub const CATEGORIES: [(Category, &str, &str); 4] = [
    (
        Category::Events,
        "logEvents",
        "Mode changes, initialization and event handling",
    ),
    (Category::StatusWarning, "logStatusWarning", "Calls that return Warning"),
    (
        Category::StatusError,
        "logStatusError",
        "Calls that return Error or Fatal, with the reason",
    ),
    (Category::All, "logAll", "Every call, with its arguments"),
];

impl Category {
    /// The category for a name from fmiXSetDebugLogging.
    pub fn from_name(name: &str) -> Option<Self> {
        CATEGORIES.iter().find(|(_, n, _)| *n == name).map(|(c, _, _)| *c)
    }

    fn name(self) -> &'static str {
        CATEGORIES[self as usize].1
    }
}

/// The importer's callback, whichever standard it came through.
#[derive(Clone, Copy)]
pub enum Callback {
    Fmi2 {
        logger: fmi2CallbackLogger,
        environment: *mut c_void,
    },
    Fmi3 {
        log_message: fmi3LogMessageCallback,
        environment: *mut c_void,
    },
}

/// An instance's logger: the callback plus what the importer switched on.
pub struct Logger {
    callback: Callback,
    instance_name: CString,
    logging_on: bool,
    enabled: [bool; 4],
}

/// A C string from arbitrary text (interior NULs become '?').
pub fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', "?")).unwrap_or_default()
}

impl Logger {
    /// A logger; debug categories start enabled when `logging_on`.
    pub fn new(callback: Callback, instance_name: &str, logging_on: bool) -> Self {
        Self {
            callback,
            instance_name: c_string(instance_name),
            logging_on,
            enabled: [true; 4],
        }
    }

    /// A logger on the same callback that passes errors and warnings only.
    pub fn errors_only(&self) -> Self {
        Self {
            callback: self.callback,
            instance_name: self.instance_name.clone(),
            logging_on: false,
            enabled: [false; 4],
        }
    }

    /// fmiXSetDebugLogging: no names = every category; names switch only those.
    pub fn set_debug_logging(&mut self, logging_on: bool, categories: &[String]) -> Result<(), String> {
        let mut parsed = Vec::with_capacity(categories.len());
        for name in categories {
            parsed.push(Category::from_name(name).ok_or_else(|| {
                let known: Vec<&str> = CATEGORIES.iter().map(|c| c.1).collect();
                format!("unknown log category \"{name}\" (declared: {})", known.join(", "))
            })?);
        }
        self.logging_on = logging_on;
        if parsed.is_empty() {
            self.enabled = [logging_on; 4];
        } else {
            for category in parsed {
                self.enabled[category as usize] = logging_on;
            }
        }
        Ok(())
    }

    /// True when a message of `category` would be passed on. Errors and warnings always are:
    /// an importer that switched debug logging off still learns why a call failed.
    pub fn wants(&self, category: Category) -> bool {
        match category {
            Category::StatusError | Category::StatusWarning => true,
            _ => self.logging_on && self.enabled[category as usize],
        }
    }

    /// Passes `message` to the importer if `category` is wanted.
    pub fn log(&self, status: Status, category: Category, message: &str) {
        if !self.wants(category) {
            return;
        }
        let category_name = c_string(category.name());
        let text = c_string(message);
        match self.callback {
            Callback::Fmi2 {
                logger: Some(logger),
                environment,
            } => {
                // SAFETY: the importer gave us this callback for exactly this use; every
                // string is a valid NUL-terminated C string that outlives the call, and the
                // format is "%s" so the message is never interpreted.
                super::handle::outside_call(|| unsafe {
                    logger(
                        environment,
                        self.instance_name.as_ptr(),
                        status,
                        category_name.as_ptr(),
                        c"%s".as_ptr(),
                        text.as_ptr(),
                    );
                });
            }
            Callback::Fmi3 {
                log_message: Some(log_message),
                environment,
            } => {
                // SAFETY: as above; FMI 3's callback is not variadic.
                super::handle::outside_call(|| unsafe {
                    log_message(environment, status, category_name.as_ptr(), text.as_ptr())
                });
            }
            _ => {}
        }
    }
}
