fn main() {
    fmi_description::bindings::generate_bindings();
}
