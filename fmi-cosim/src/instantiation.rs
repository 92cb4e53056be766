//! Which instance an instantiate call makes, or why it makes none: the policy every binding
//! shares, the C functions of both standards and the WebAssembly component alike. Each
//! binding turns its own arguments into an [`Instantiation`] and hands over the host's
//! logger.

use crate::abi::Exports;
use crate::logging::{Category, LogSink};
use crate::standard::InterfaceType;
use crate::status::Status;

/// One instantiate call, its strings already read (`None`: NULL or not UTF-8).
pub(crate) struct Instantiation<'a> {
    /// The function's name in its standard, for the messages.
    pub function: &'static str,
    /// What the standard calls the token: `fmuGUID` or `instantiationToken`.
    pub token_name: &'static str,
    pub name: Option<&'a str>,
    pub token: Option<&'a str>,
    pub logging_on: bool,
    pub interface: InterfaceType,
    /// Why the call is refused before the token is even looked at, if it is.
    pub refusal: Option<String>,
}

impl Instantiation<'_> {
    /// The new instance, logging to the sink `logger` makes for its name; or `None`, with
    /// the reason logged to the host.
    pub fn instance<I: Exports, L: LogSink + 'static>(
        self,
        logger: impl Fn(&str) -> L,
    ) -> Option<I> {
        let function = self.function;
        let token_name = self.token_name;
        let Some(name) = self.name.filter(|n| !n.trim().is_empty()) else {
            logger("").log(
                Status::Error,
                Category::Error,
                &format!("{function}: instanceName is NULL, empty or not UTF-8"),
            );
            return None;
        };
        let logger = logger(name);
        let refuse = |logger: L, message: &str| {
            logger.log(
                Status::Error,
                Category::Error,
                &format!("{function}: {message}"),
            );
            None
        };
        if let Some(refusal) = self.refusal {
            return refuse(logger, &refusal);
        }
        let Some(token) = self.token else {
            return refuse(logger, &format!("{token_name} is NULL or not UTF-8"));
        };
        let Some(new) = I::constructor(token) else {
            return refuse(
                logger,
                &format!(
                    "{token_name} {token} matches none of the models in this binary ({}); \
                     the modelDescription.xml and the binary come from different builds",
                    I::describe()
                ),
            );
        };
        if self.interface == InterfaceType::ModelExchange && !I::offers_model_exchange(token) {
            return refuse(
                logger,
                &format!(
                    "the model of {token_name} {token} implements co-simulation only (its \
                     description has no <ModelExchange>)"
                ),
            );
        }
        Some(new(Box::new(logger), self.logging_on, self.interface))
    }
}
