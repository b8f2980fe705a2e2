//! The `quadlab` binary: the library's command line ([`quadlab::cli::main`]), with the built-in
//! laws only. A program that registers its own laws calls the same entry
//! (`examples/custom_law/`).

fn main() -> std::process::ExitCode {
    quadlab::cli::main()
}
