//! Keeps ARCHITECTURE.md honest: its module table says which top-level modules each module may
//! import, and this test fails when the code imports something the table does not allow, when a
//! module in `src/` has no row, when a row names a module that no longer exists, or when a row
//! allows a module that is not below it (the rows list layers top-down).
//!
//! It reads the sources as text and uses only the standard library, so that it checks the layering
//! without depending on the crate compiling or on any parser crate.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

/// What one table row allows its modules to import.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Allowed {
    Every,
    Only(BTreeSet<String>),
}

impl Allowed {
    fn permits(&self, module: &str) -> bool {
        match self {
            Allowed::Every => true,
            Allowed::Only(set) => set.contains(module),
        }
    }

    fn describe(&self) -> String {
        match self {
            Allowed::Every => "every module".to_string(),
            Allowed::Only(set) if set.is_empty() => "nothing".to_string(),
            Allowed::Only(set) => set.iter().cloned().collect::<Vec<_>>().join(", "),
        }
    }
}

#[derive(Debug, PartialEq, Eq)]
struct Row {
    /// 1-based line in ARCHITECTURE.md, for pointing at a stale row.
    line: usize,
    modules: Vec<String>,
    allowed: Allowed,
}

/// One failure; ordered by file and numeric line so that the report reads top to bottom.
#[derive(Debug, PartialEq, Eq, PartialOrd, Ord)]
struct Problem {
    path: String,
    line: usize,
    text: String,
}

impl std::fmt::Display for Problem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.line == 0 {
            write!(f, "{}: {}", self.path, self.text)
        } else {
            write!(f, "{}:{}: {}", self.path, self.line, self.text)
        }
    }
}

fn crate_root() -> PathBuf {
    // `option_env!` rather than `env!` so the file also builds with a bare `rustc --test`.
    option_env!("CARGO_MANIFEST_DIR")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("CARGO_MANIFEST_DIR").map(PathBuf::from))
        .unwrap_or_else(|| std::env::current_dir().expect("current directory is readable"))
}

fn is_ident_char(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// Splits a table line into trimmed cells. A `|` inside a code span or escaped as `\|` belongs to
/// the cell, since prose such as `bench sim|raster` would otherwise shift every later column.
fn split_cells(line: &str) -> Vec<String> {
    let line = line.trim();
    let line = line.strip_prefix('|').unwrap_or(line);
    let mut cells = Vec::new();
    let mut cell = String::new();
    let mut in_code = false;
    let mut prev = '\0';
    for c in line.chars() {
        match c {
            '`' => {
                in_code = !in_code;
                cell.push(c);
            }
            '|' if !in_code && prev != '\\' => cells.push(std::mem::take(&mut cell)),
            _ => cell.push(c),
        }
        prev = c;
    }
    if !cell.trim().is_empty() {
        cells.push(cell);
    }
    cells.into_iter().map(|c| c.trim().to_string()).collect()
}

/// Words of a cell with backticks and punctuation stripped; `bev::png` gives `bev`, because the
/// check is per top-level module.
fn words(cell: &str) -> Vec<String> {
    cell.split(|c: char| !(is_ident_char(c) || c == ':' || c == '.'))
        .map(|w| w.trim_matches(|c: char| c == ':' || c == '.'))
        .filter(|w| !w.is_empty())
        .map(|w| w.split("::").next().unwrap_or(w).to_string())
        .collect()
}

/// Module names in a module cell: the backticked names when there are any (so a parenthetical
/// remark is not mistaken for a module), otherwise the bare words; file names like `main.rs`
/// are not modules.
fn module_cell_names(cell: &str) -> Vec<String> {
    let spans: Vec<&str> = cell.split('`').skip(1).step_by(2).collect();
    let source = if spans.is_empty() {
        cell.to_string()
    } else {
        spans.join(" ")
    };
    source
        .split(|c: char| c == ',' || c.is_whitespace())
        .map(|w| w.trim_matches(|c: char| matches!(c, ';' | ':' | '.' | '(' | ')' | '`')))
        .filter(|w| !w.is_empty() && !w.ends_with(".rs"))
        .map(str::to_string)
        .collect()
}

/// Reads the first table whose header has a `module` and a `may depend on` column. Words in the
/// dependency cell count only when they name a known module, which lets the cell also mention
/// external crates, `std` and prose.
fn parse_table(markdown: &str, known: &BTreeSet<String>) -> Result<Vec<Row>, String> {
    let lines: Vec<&str> = markdown.lines().collect();
    let (header_at, header) = lines
        .iter()
        .enumerate()
        .filter(|(_, l)| l.trim_start().starts_with('|'))
        .map(|(i, l)| {
            let cells: Vec<String> = split_cells(l).iter().map(|c| c.to_lowercase()).collect();
            (i, cells)
        })
        .find(|(_, cells)| {
            cells.iter().any(|c| c == "module") && cells.iter().any(|c| c == "may depend on")
        })
        .ok_or("no table with `module` and `may depend on` columns")?;
    let module_col = header
        .iter()
        .position(|c| c == "module")
        .expect("found above");
    let deps_col = header
        .iter()
        .position(|c| c == "may depend on")
        .expect("found above");

    let mut rows = Vec::new();
    for (i, line) in lines.iter().enumerate().skip(header_at + 1) {
        let trimmed = line.trim();
        if !trimmed.starts_with('|') {
            break;
        }
        if trimmed
            .chars()
            .all(|c| matches!(c, '|' | '-' | ':' | ' ' | '\t'))
        {
            continue;
        }
        let mut cells = split_cells(line);
        if cells.len() < header.len() {
            // An unbalanced backtick swallowed the rest of the row; the plain split is better.
            cells = trimmed
                .trim_matches('|')
                .split('|')
                .map(|c| c.trim().to_string())
                .collect();
        }
        if cells.len() < header.len() {
            return Err(format!(
                "ARCHITECTURE.md:{}: row has {} cells, the header has {}",
                i + 1,
                cells.len(),
                header.len()
            ));
        }
        // Extra cells come from a stray `|` in free text, so count the dependency column from the
        // right when the column is right of the module column.
        let deps_index = if deps_col > module_col {
            cells.len() - (header.len() - deps_col)
        } else {
            deps_col
        };
        let deps = &cells[deps_index];
        let allowed = if deps.to_lowercase().contains("every module") {
            Allowed::Every
        } else {
            Allowed::Only(
                words(deps)
                    .into_iter()
                    .filter(|w| known.contains(w))
                    .collect(),
            )
        };
        rows.push(Row {
            line: i + 1,
            modules: module_cell_names(&cells[module_col]),
            allowed,
        });
    }
    Ok(rows)
}

/// Replaces comments and the contents of string and char literals with spaces, keeping every
/// newline, so that a `crate::` in a doc comment or a format string is not an import and line
/// numbers still match the original file.
fn blank_comments_and_literals(source: &str) -> String {
    let c: Vec<char> = source.chars().collect();
    let mut out = c.clone();
    let n = c.len();
    let at = |i: usize| c.get(i).copied().unwrap_or('\0');
    let mut blank = |from: usize, to: usize| {
        for ch in out.iter_mut().take(to.min(n)).skip(from) {
            if *ch != '\n' {
                *ch = ' ';
            }
        }
    };
    let mut i = 0;
    while i < n {
        let prev_is_ident = i > 0 && is_ident_char(c[i - 1]);
        if c[i] == '/' && at(i + 1) == '/' {
            let end = (i..n).find(|&j| c[j] == '\n').unwrap_or(n);
            blank(i, end);
            i = end;
        } else if c[i] == '/' && at(i + 1) == '*' {
            // Rust block comments nest.
            let start = i;
            let mut depth = 0;
            while i < n {
                if c[i] == '/' && at(i + 1) == '*' {
                    depth += 1;
                    i += 2;
                } else if c[i] == '*' && at(i + 1) == '/' {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
            blank(start, i);
        } else if !prev_is_ident && (c[i] == 'r' || (matches!(c[i], 'b' | 'c') && at(i + 1) == 'r'))
        {
            let r = if c[i] == 'r' { i } else { i + 1 };
            let hashes = (r + 1..n).take_while(|&j| c[j] == '#').count();
            if at(r + 1 + hashes) == '"' {
                let body = r + 2 + hashes;
                let end = (body..n)
                    .find(|&j| c[j] == '"' && (1..=hashes).all(|k| at(j + k) == '#'))
                    .map_or(n, |j| j + 1 + hashes);
                blank(i, end);
                i = end;
            } else {
                // An identifier such as `r#type` or `break`: skip it whole so that its inner
                // letters are not taken for a raw-string prefix.
                i = (i..n)
                    .find(|&j| !is_ident_char(c[j]))
                    .unwrap_or(n)
                    .max(i + 1);
            }
        } else if c[i] == '"' {
            let mut j = i + 1;
            while j < n && c[j] != '"' {
                j += if c[j] == '\\' { 2 } else { 1 };
            }
            let end = (j + 1).min(n);
            blank(i, end);
            i = end;
        } else if c[i] == '\'' {
            if at(i + 1) == '\\' {
                // Escaped char such as '\'' or '\u{1F600}': the escaped char is never the end.
                let end = (i + 3..n).find(|&j| c[j] == '\'').map_or(n, |j| j + 1);
                blank(i, end);
                i = end;
            } else if at(i + 2) == '\'' && at(i + 1) != '\n' {
                blank(i, i + 3);
                i += 3;
            } else {
                // A lifetime or loop label such as 'a or 'outer: not a literal.
                i += 1;
            }
        } else {
            i += 1;
        }
    }
    out.into_iter().collect()
}

/// Finds every `crate::NAME` (and `$crate::NAME`) in blanked code and returns the 1-based line
/// and first segment of each; a group `crate::{a::X, b}` gives one entry per first-level item.
/// `self` and globs name the crate root, not a module, so they are left out.
fn crate_paths(code: &str) -> Vec<(usize, String)> {
    let c: Vec<char> = code.chars().collect();
    let n = c.len();
    let at = |i: usize| c.get(i).copied().unwrap_or('\0');
    let skip_ws = |mut i: usize| {
        while i < n && c[i].is_whitespace() {
            i += 1;
        }
        i
    };
    let line_of = |i: usize| 1 + c[..i].iter().filter(|&&ch| ch == '\n').count();
    let ident_at = |i: usize| {
        let start = if at(i) == 'r' && at(i + 1) == '#' {
            i + 2
        } else {
            i
        };
        let end = (start..n).find(|&j| !is_ident_char(c[j])).unwrap_or(n);
        (c[start..end].iter().collect::<String>(), end)
    };
    let mut found = Vec::new();
    let mut push = |i: usize, name: String| {
        if !name.is_empty() && !matches!(name.as_str(), "self" | "super" | "crate") {
            found.push((line_of(i), name));
        }
    };

    let word: Vec<char> = "crate".chars().collect();
    let mut i = 0;
    while i + word.len() <= n {
        let is_word = c[i..i + word.len()] == word[..]
            && (i == 0 || !is_ident_char(c[i - 1]))
            && !is_ident_char(at(i + word.len()));
        if !is_word {
            i += 1;
            continue;
        }
        let mut j = skip_ws(i + word.len());
        i += word.len();
        // `pub(crate)` and `extern crate x` are not paths.
        if !(at(j) == ':' && at(j + 1) == ':') {
            continue;
        }
        j = skip_ws(j + 2);
        if at(j) != '{' {
            let (name, _) = ident_at(j);
            push(j, name);
            continue;
        }
        // A group: record the first segment of each item at depth 1.
        let mut depth = 1;
        j += 1;
        let mut expect_item = true;
        while j < n && depth > 0 {
            if expect_item {
                j = skip_ws(j);
                if is_ident_char(at(j)) {
                    let (name, end) = ident_at(j);
                    push(j, name);
                    j = end;
                }
                expect_item = false;
                continue;
            }
            match c[j] {
                '{' => depth += 1,
                '}' => depth -= 1,
                ',' if depth == 1 => expect_item = true,
                _ => {}
            }
            j += 1;
        }
        i = j;
    }
    found
}

/// Top-level modules: `src/NAME.rs` and `src/NAME/mod.rs`; lib.rs and main.rs are the roots.
fn discover_modules(src: &Path) -> BTreeSet<String> {
    let entries = fs::read_dir(src).unwrap_or_else(|e| panic!("reading {}: {e}", src.display()));
    let mut modules = BTreeSet::new();
    for entry in entries {
        let path = entry.expect("directory entry is readable").path();
        let name = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        if path.is_dir() {
            if path.join("mod.rs").is_file() {
                modules.insert(name);
            }
        } else if path.extension().is_some_and(|e| e == "rs") && name != "lib" && name != "main" {
            modules.insert(name);
        }
    }
    modules
}

fn rust_files(dir: &Path, files: &mut Vec<PathBuf>) {
    let entries = fs::read_dir(dir).unwrap_or_else(|e| panic!("reading {}: {e}", dir.display()));
    for entry in entries {
        let path = entry.expect("directory entry is readable").path();
        if path.is_dir() {
            rust_files(&path, files);
        } else if path.extension().is_some_and(|e| e == "rs") {
            files.push(path);
        }
    }
}

/// The top-level module a file (relative to `src/`, `/`-separated) belongs to; `None` for the
/// crate roots and for `src/bin/`, whose files are separate crates where `crate::` means
/// something else.
fn owner(relative: &str, modules: &BTreeSet<String>) -> Option<String> {
    let (first, rest) = match relative.split_once('/') {
        Some((dir, rest)) => (dir, Some(rest)),
        None => (relative.strip_suffix(".rs")?, None),
    };
    if rest.is_none() && (first == "lib" || first == "main") {
        return None;
    }
    modules.get(first).cloned()
}

fn check(root: &Path) -> Vec<Problem> {
    let md_path = root.join("ARCHITECTURE.md");
    let markdown = fs::read_to_string(&md_path)
        .unwrap_or_else(|e| panic!("reading {}: {e}", md_path.display()));
    let src = root.join("src");
    let modules = discover_modules(&src);
    let rows = parse_table(&markdown, &modules).unwrap_or_else(|e| panic!("ARCHITECTURE.md: {e}"));

    let mut problems = Vec::new();
    let mut allowed: BTreeMap<String, Allowed> = BTreeMap::new();
    for row in &rows {
        for module in &row.modules {
            if !modules.contains(module) {
                problems.push(Problem {
                    path: "ARCHITECTURE.md".to_string(),
                    line: row.line,
                    text: format!(
                        "row names module `{module}`, but there is no src/{module}.rs or \
                         src/{module}/mod.rs"
                    ),
                });
            } else if allowed
                .insert(module.clone(), row.allowed.clone())
                .is_some()
            {
                problems.push(Problem {
                    path: "ARCHITECTURE.md".to_string(),
                    line: row.line,
                    text: format!("module `{module}` has more than one row"),
                });
            }
        }
    }
    // The table lists layers top-down: a module may use only modules of the rows below its own,
    // so the allowed lists cannot form a cycle or reach up a layer.
    let row_of: BTreeMap<&str, usize> = rows
        .iter()
        .enumerate()
        .flat_map(|(k, r)| r.modules.iter().map(move |m| (m.as_str(), k)))
        .collect();
    for (k, row) in rows.iter().enumerate() {
        let Allowed::Only(set) = &row.allowed else {
            continue;
        };
        for dep in set {
            if row_of.get(dep.as_str()).is_some_and(|d| *d <= k) {
                problems.push(Problem {
                    path: "ARCHITECTURE.md".to_string(),
                    line: row.line,
                    text: format!(
                        "`{}` may depend on `{dep}`, which is not in a row below it (the \
                         table lists layers top-down)",
                        row.modules.join("`, `")
                    ),
                });
            }
        }
    }
    for module in modules.iter().filter(|m| !allowed.contains_key(*m)) {
        let file = if src.join(module).join("mod.rs").is_file() {
            format!("src/{module}/mod.rs")
        } else {
            format!("src/{module}.rs")
        };
        problems.push(Problem {
            path: file,
            line: 0,
            text: format!("module {module} has no row in ARCHITECTURE.md"),
        });
    }

    let mut files = Vec::new();
    rust_files(&src, &mut files);
    for file in files {
        let relative = file
            .strip_prefix(&src)
            .expect("walked from src")
            .components()
            .map(|c| c.as_os_str().to_string_lossy().into_owned())
            .collect::<Vec<_>>()
            .join("/");
        let Some(from) = owner(&relative, &modules) else {
            continue;
        };
        // A module without a row is reported once above, not once per import.
        let Some(rule) = allowed.get(&from) else {
            continue;
        };
        let source =
            fs::read_to_string(&file).unwrap_or_else(|e| panic!("reading {}: {e}", file.display()));
        for (line, to) in crate_paths(&blank_comments_and_literals(&source)) {
            if to != from && modules.contains(&to) && !rule.permits(&to) {
                problems.push(Problem {
                    path: format!("src/{relative}"),
                    line,
                    text: format!(
                        "module {from} uses crate::{to} (ARCHITECTURE.md allows {from}: {})",
                        rule.describe()
                    ),
                });
            }
        }
    }
    problems.sort();
    problems.dedup();
    problems
}

#[test]
fn architecture_md_is_what_the_code_imports() {
    let problems = check(&crate_root());
    if !problems.is_empty() {
        let list: Vec<String> = problems.iter().map(ToString::to_string).collect();
        panic!(
            "ARCHITECTURE.md and the imports in src/ disagree ({} problems); change the import or \
             the table:\n{}",
            problems.len(),
            list.join("\n")
        );
    }
}

/// Two invariants of ARCHITECTURE.md: the command line (clap) lives in `cli` and `main.rs` only,
/// and Python (pyo3) in `traffic/sumo.rs` only. Comments and string literals do not count.
#[test]
fn clap_lives_only_in_cli_and_pyo3_only_in_traffic_sumo() {
    let src = crate_root().join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let mut problems = Vec::new();
    for file in files {
        let relative = file
            .strip_prefix(&src)
            .expect("walked from src")
            .to_string_lossy()
            .replace('\\', "/");
        let code = blank_comments_and_literals(
            &fs::read_to_string(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display())),
        );
        let uses = |name: &str| {
            code.lines().enumerate().find_map(|(i, l)| {
                l.match_indices(name)
                    .any(|(k, _)| {
                        let before = l[..k].chars().next_back();
                        let after = l[k + name.len()..].chars().next();
                        !before.is_some_and(is_ident_char) && !after.is_some_and(is_ident_char)
                    })
                    .then_some(i + 1)
            })
        };
        let cli = relative == "main.rs" || relative.starts_with("cli/");
        if let (false, Some(line)) = (cli, uses("clap")) {
            problems.push(format!("src/{relative}:{line}: clap outside cli"));
        }
        if let (false, Some(line)) = (relative == "traffic/sumo.rs", uses("pyo3")) {
            problems.push(format!(
                "src/{relative}:{line}: pyo3 outside traffic/sumo.rs"
            ));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[cfg(test)]
mod parser {
    use super::*;

    fn known(names: &[&str]) -> BTreeSet<String> {
        names.iter().map(ToString::to_string).collect()
    }

    fn paths(source: &str) -> Vec<(usize, String)> {
        crate_paths(&blank_comments_and_literals(source))
    }

    fn names(found: &[(usize, String)]) -> Vec<&str> {
        found.iter().map(|(_, n)| n.as_str()).collect()
    }

    #[test]
    fn grouped_use_gives_each_first_level_module() {
        let found = paths(
            "use crate::{geom::Vec2, map::{Map, Lane}, sim};\n\
             use crate::{\n    self,\n    traffic::{self, demand},\n    *,\n};\n",
        );
        assert_eq!(names(&found), ["geom", "map", "sim", "traffic"]);
        assert_eq!(found[3].0, 4);
    }

    #[test]
    fn inline_and_macro_paths_count_but_visibility_does_not() {
        let found = paths(
            "pub(crate) fn f() -> crate::traffic::AgentClass {\n\
             crate::traffic::AgentClass::Pedestrian }\n\
             extern crate alloc;\n\
             macro_rules! m { () => { $crate::geom::Vec2::ZERO } }\n\
             use crate :: rng;\n",
        );
        assert_eq!(
            found,
            [
                (1, "traffic".to_string()),
                (2, "traffic".to_string()),
                (4, "geom".to_string()),
                (5, "rng".to_string()),
            ]
        );
    }

    #[test]
    fn comments_and_literals_are_not_imports() {
        let source = r##"
//! See [`crate::viz`].
/// Uses crate::bev.
// crate::plot
/* outer /* nested crate::dataset */ still comment crate::bench */
fn f<'a>(x: &'a str) -> char {
    let s = "crate::cli \" crate::doctor";
    let r = r#"crate::osm "quoted" crate::map"#;
    let b = br"crate::fsutil";
    let q = '"';
    let e = '\'';
    'outer: loop { break 'outer; }
    let _ = crate::geom::Vec2::ZERO;
    '\u{1F600}'
}
"##;
        let blanked = blank_comments_and_literals(source);
        assert_eq!(blanked.lines().count(), source.lines().count());
        assert_eq!(crate_paths(&blanked), [(13, "geom".to_string())]);
        assert!(blanked.contains("fn f<'a>(x: &'a str)"), "lifetimes kept");
        assert!(blanked.contains("'outer: loop"), "labels kept");
    }

    #[test]
    fn table_reads_both_layouts_and_ignores_non_modules() {
        let modules = known(&["cli", "sim", "bev", "plot", "geom", "bench", "runtime"]);
        let three = "intro\n\n\
            | module | holds | may depend on |\n\
            |---|---|---|\n\
            | `cli` | clap | every module |\n\
            | `runtime` | venv | std |\n\
            | `bench` | `flowsim bench sim|raster` timings | sim, bev (renderer); tch |\n\
            | `plot` | PNGs | `bev::png`, fsutil, font8x8 |\n\
            Planned: `model`.\n\
            | `geom` | after the table | cli |\n";
        let rows = parse_table(three, &modules).expect("three-column table parses");
        assert_eq!(rows.len(), 4);
        assert_eq!(rows[0].allowed, Allowed::Every);
        assert_eq!(rows[1].allowed, Allowed::Only(known(&[])));
        assert_eq!(rows[2].allowed, Allowed::Only(known(&["sim", "bev"])));
        assert_eq!(rows[3].allowed, Allowed::Only(known(&["bev"])));
        assert_eq!(rows[3].line, 8);

        let four = "| layer | module | holds | may depend on |\n\
            |---|---|---|---|\n\
            | entry | `main.rs`, `cli` | clap | every module |\n\
            | core | `sim`, `geom` | stepping | `geom`; nalgebra |\n";
        let rows = parse_table(four, &modules).expect("four-column table parses");
        assert_eq!(rows[0].modules, ["cli"]);
        assert_eq!(rows[1].modules, ["sim", "geom"]);
        assert_eq!(rows[1].allowed, Allowed::Only(known(&["geom"])));
    }

    #[test]
    fn files_belong_to_their_top_level_module() {
        let modules = known(&["sim", "geom"]);
        assert_eq!(owner("sim/route.rs", &modules).as_deref(), Some("sim"));
        assert_eq!(owner("sim/mod.rs", &modules).as_deref(), Some("sim"));
        assert_eq!(owner("geom.rs", &modules).as_deref(), Some("geom"));
        assert_eq!(owner("lib.rs", &modules), None);
        assert_eq!(owner("main.rs", &modules), None);
        assert_eq!(owner("bin/tool.rs", &modules), None);
    }
}
