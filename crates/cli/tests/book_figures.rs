//! Every figure in the book is a committed result: each file of `book/src/img/` has a
//! byte-identical twin under `results/`, where the folder's README names the command that made
//! it (the index: `results/README.md`).

use std::path::{Path, PathBuf};

fn repo(path: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(path)
}

fn files_under(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let p = entry.unwrap().path();
        if p.is_dir() {
            files_under(&p, out);
        } else {
            out.push(p);
        }
    }
}

#[test]
fn every_book_figure_is_a_file_under_results() {
    let mut results = Vec::new();
    files_under(&repo("results"), &mut results);
    let mut figures = Vec::new();
    files_under(&repo("book/src/img"), &mut figures);
    assert!(!figures.is_empty());
    let mut orphans = Vec::new();
    for fig in &figures {
        let bytes = std::fs::read(fig).unwrap();
        let twin = results.iter().any(|r| {
            std::fs::metadata(r).is_ok_and(|m| m.len() == bytes.len() as u64)
                && std::fs::read(r).is_ok_and(|b| b == bytes)
        });
        if !twin {
            orphans.push(fig.file_name().unwrap().to_string_lossy().into_owned());
        }
    }
    assert!(
        orphans.is_empty(),
        "book figures with no twin under results/: {orphans:?}"
    );
}

#[test]
fn every_results_folder_has_a_readme_and_is_indexed() {
    let index = std::fs::read_to_string(repo("results/README.md")).unwrap();
    for entry in std::fs::read_dir(repo("results")).unwrap() {
        let p = entry.unwrap().path();
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        if p.is_dir() {
            assert!(
                p.join("README.md").exists(),
                "results/{name}/ has no README.md"
            );
            assert!(
                index.contains(&format!("`{name}/`")),
                "results/README.md misses {name}/"
            );
        } else if name != "README.md" {
            assert!(index.contains(&name), "results/README.md misses {name}");
        }
    }
}

#[test]
fn every_history_folder_has_a_readme_and_is_indexed_twice() {
    let top = std::fs::read_to_string(repo("results/README.md")).unwrap();
    let index = std::fs::read_to_string(repo("results/history/README.md")).unwrap();
    let mut folders = 0;
    for entry in std::fs::read_dir(repo("results/history")).unwrap() {
        let p = entry.unwrap().path();
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        if !p.is_dir() {
            assert_eq!(name, "README.md", "a loose file in results/history: {name}");
            continue;
        }
        folders += 1;
        assert!(
            p.join("README.md").exists(),
            "results/history/{name}/ has no README.md"
        );
        assert!(
            index.contains(&format!("[`{name}/`]({name}/README.md)")),
            "results/history/README.md misses {name}/"
        );
        assert!(
            top.contains(&format!("(history/{name}/README.md)")),
            "results/README.md misses history/{name}/"
        );
    }
    assert!(folders >= 9, "results/history/ holds {folders} folders");
}
