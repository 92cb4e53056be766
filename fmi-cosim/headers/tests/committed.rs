//! The bindings fmi-cosim is written in are those of the official headers.

#[test]
fn the_committed_bindings_are_what_the_official_headers_give() {
    for standard in fmi_headers::Standard::BOTH {
        let fresh = fmi_headers::bindings(standard).unwrap();
        let path = standard.committed();
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            fresh == committed,
            "{} is stale: run `cargo run -p fmi-headers`",
            path.display()
        );
    }
}
