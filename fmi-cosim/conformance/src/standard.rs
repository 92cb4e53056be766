//! The two standards an instance can be driven through, and its two interfaces.

/// The interface an instance is instantiated for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    CoSimulation,
    ModelExchange,
}

/// The standard an instance is driven through.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Standard {
    Fmi2,
    Fmi3,
}

impl Standard {
    pub const BOTH: [Standard; 2] = [Standard::Fmi2, Standard::Fmi3];

    pub fn other(self) -> Standard {
        match self {
            Standard::Fmi2 => Standard::Fmi3,
            Standard::Fmi3 => Standard::Fmi2,
        }
    }

    /// The name of an FMI 2.0 function in this standard, for messages: `fmi2DoStep` ->
    /// `fmi3DoStep`, `fmi2GetReal` -> `fmi3GetFloat64`.
    pub fn function(self, fmi2_name: &str) -> String {
        match self {
            Standard::Fmi2 => fmi2_name.to_owned(),
            Standard::Fmi3 => fmi2_name
                .replace("fmi2", "fmi3")
                .replace("FMUstate", "FMUState")
                .replace("DeSerialize", "Deserialize")
                .replace("GetReal", "GetFloat64")
                .replace("SetReal", "SetFloat64"),
        }
    }
}
