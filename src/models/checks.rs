//! The conditions on parameters that their declarations cannot state, worded alike for every
//! model.

/// `x = value` unless it satisfies `ok`, for parameter checks that name what is wrong.
pub fn require(name: &str, value: f64, ok: bool, rule: &str) -> Result<(), String> {
    if ok {
        Ok(())
    } else {
        Err(format!("{name} = {value:?} is invalid: {rule}"))
    }
}

/// Why `number`, given for the mode variable `name`, is not one of the `n_modes` in use, if
/// it is not: both models word it alike, naming the variables as `name = value`, which a
/// composition qualifies with the component's name.
pub fn mode_refusal(name: &str, number: i32, n_modes: i32) -> Option<String> {
    (number > n_modes).then(|| {
        format!("{name} = {number} is not a mode in use: n_modes = {n_modes} allows 1 to {n_modes}")
    })
}
