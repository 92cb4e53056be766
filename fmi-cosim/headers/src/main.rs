//! Writes fmi-cosim's committed bindings of the official FMI headers (see the library).

use std::process::ExitCode;

fn main() -> ExitCode {
    for standard in fmi_headers::Standard::BOTH {
        let path = standard.committed();
        let written = fmi_headers::bindings(standard)
            .and_then(|text| std::fs::write(&path, text).map_err(|e| e.to_string()));
        match written {
            Ok(()) => println!("wrote {}", path.display()),
            Err(message) => {
                eprintln!("fmi-headers: {}: {message}", path.display());
                return ExitCode::FAILURE;
            }
        }
    }
    ExitCode::SUCCESS
}
