pub mod edge_cases;
