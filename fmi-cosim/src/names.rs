//! A component's messages in the names of the composition that holds it.

/// `message` of the component `component` with each of its variables `names` that the message
/// names as `name = value` written `component.name`: `mode_in = 3 is not a mode in use:
/// n_modes = 2 ...` of the plant becomes `plant.mode_in = 3 ... plant.n_modes = 2 ...`. A
/// name that is part of a longer one, or already qualified, is left alone.
pub fn qualified_names(component: &str, names: &[&str], message: &str) -> String {
    let mut qualified = String::with_capacity(message.len() + 4 * component.len());
    let mut rest = message;
    let is_name = |c: char| c.is_ascii_alphanumeric() || c == '_';
    let mut previous: Option<char> = None;
    while let Some(start) = rest.find(is_name) {
        let (before, word_start) = rest.split_at(start);
        qualified.push_str(before);
        let end = word_start
            .find(|c: char| !is_name(c))
            .unwrap_or(word_start.len());
        let (word, after) = word_start.split_at(end);
        let preceding = before.chars().next_back().or(previous);
        if preceding != Some('.') && after.starts_with(" = ") && names.contains(&word) {
            qualified.push_str(component);
            qualified.push('.');
        }
        qualified.push_str(word);
        previous = word.chars().next_back();
        rest = after;
    }
    qualified.push_str(rest);
    qualified
}

#[cfg(test)]
mod tests {
    use super::qualified_names;

    #[test]
    fn only_the_components_own_names_in_assignments_are_qualified() {
        let names = ["mode_in", "n_modes", "u", "dI1", "I1"];
        assert_eq!(
            qualified_names(
                "plant",
                &names,
                "mode_in = 3 is not a mode in use: n_modes = 2 allows 1 to 2"
            ),
            "plant.mode_in = 3 is not a mode in use: plant.n_modes = 2 allows 1 to 2"
        );
        // not assignments, parts of longer names, already qualified, unknown names
        assert_eq!(
            qualified_names(
                "plant",
                &names,
                "dI1 = -0.5: I1 + dI1 = -0.3 with u, xu = 1, a.u = 2, w = 3"
            ),
            "plant.dI1 = -0.5: I1 + plant.dI1 = -0.3 with u, xu = 1, a.u = 2, w = 3"
        );
        assert_eq!(qualified_names("plant", &names, ""), "");
    }
}
