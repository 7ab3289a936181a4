pub mod toml_fuzz;
