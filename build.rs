//! The models' Rust bindings, generated from `modelDescription/` (see
//! `fmi-description/src/bindings.rs`).

fn main() {
    fmi_description::bindings::generate_bindings();
}
