//! Case files: read the TOML, merge each `[[load_case]]` over the base case,
//! and deserialise into the typed [`schema::CaseSpec`]. Every error names
//! the file, the line and the key path.

mod either;
pub mod locate;
pub mod schema;
pub mod schema_bem;
pub mod schema_cummins;
pub mod schema_mooring;
pub mod schema_morison;
pub mod schema_spm;
pub mod schema_strip;
pub mod source;

use anyhow::{Result, anyhow, bail};

use locate::KeyLocator;
use schema::CaseSpec;
pub use source::{FileSource, SourceFile, read_regular_file, utf8};

/// One load case: the base case with one `[[load_case]]` table merged over it.
#[derive(Debug, Clone)]
pub struct LoadCase {
    pub name: String,
    /// Index among the `[[load_case]]` tables (None: the case has none).
    pub index: Option<usize>,
    pub spec: CaseSpec,
}

/// A parsed case file.
#[derive(Debug)]
pub struct Case {
    /// The file as shown in messages.
    pub display_name: String,
    /// Relative paths in the case resolve against this.
    pub source: FileSource,
    pub title: Option<String>,
    pub load_cases: Vec<LoadCase>,
    /// The names of the `[[load_case]]` tables, in order (known before
    /// their specs are).
    load_case_names: Vec<String>,
    locator: KeyLocator,
    /// The TOML text it was parsed from (overrides re-parse it).
    text: String,
    /// The name of the load case of a case without `[[load_case]]` tables.
    stem: String,
}

/// Recursively merge `over` into `base`: tables merge key by key, any other
/// value replaces.
fn deep_merge(base: &mut toml::Table, over: &toml::Table) {
    for (key, value) in over {
        match (base.get_mut(key), value) {
            (Some(toml::Value::Table(b)), toml::Value::Table(o)) => deep_merge(b, o),
            _ => {
                base.insert(key.clone(), value.clone());
            }
        }
    }
}

/// The first `nan` or `inf` anywhere in a case: (load case, key path, value).
fn first_non_finite(root: &toml::Table) -> Option<(Option<usize>, String, f64)> {
    fn walk(value: &toml::Value, path: String, out: &mut Option<(String, f64)>) {
        if out.is_some() {
            return;
        }
        match value {
            toml::Value::Float(x) if !x.is_finite() => *out = Some((path, *x)),
            toml::Value::Table(t) => {
                for (k, v) in t {
                    let p = if path.is_empty() {
                        k.clone()
                    } else {
                        format!("{path}.{k}")
                    };
                    walk(v, p, out);
                }
            }
            toml::Value::Array(items) => {
                for (i, v) in items.iter().enumerate() {
                    walk(v, format!("{path}[{i}]"), out);
                }
            }
            _ => {}
        }
    }
    for (key, value) in root {
        if key == "load_case"
            && let toml::Value::Array(items) = value
        {
            for (i, item) in items.iter().enumerate() {
                let mut found = None;
                walk(item, String::new(), &mut found);
                if let Some((path, x)) = found {
                    return Some((Some(i), path, x));
                }
            }
            continue;
        }
        let mut found = None;
        walk(value, key.clone(), &mut found);
        if let Some((path, x)) = found {
            return Some((None, path, x));
        }
    }
    None
}

impl Case {
    /// Parse the case `text` read from `display_name`; `stem` names the load
    /// case of a case without `[[load_case]]` tables.
    pub fn parse(display_name: &str, stem: &str, text: &str, source: FileSource) -> Result<Case> {
        let mut root: toml::Table = text
            .parse()
            .map_err(|e: toml::de::Error| anyhow!("{display_name}: {}", e.to_string().trim_end()))?;
        let locator = KeyLocator::new(text);
        if let Some((load_case, path, value)) = first_non_finite(&root) {
            let line = locator
                .line_of(&path, load_case)
                .map(|l| format!(":{l}"))
                .unwrap_or_default();
            bail!("{display_name}{line}: {path}: must be a finite number, got {value}");
        }
        let raw_cases = match root.remove("load_case") {
            None => Vec::new(),
            Some(toml::Value::Array(items)) => items,
            Some(_) => bail!(
                "{display_name}:{}: load_case: must be an array of tables, written [[load_case]]",
                locator.line_of("load_case", None).unwrap_or(1)
            ),
        };
        let mut case = Case {
            display_name: display_name.to_string(),
            source,
            title: root.get("title").and_then(|v| v.as_str()).map(str::to_string),
            load_cases: Vec::new(),
            load_case_names: Vec::new(),
            locator,
            text: text.to_string(),
            stem: stem.to_string(),
        };
        if raw_cases.is_empty() {
            let spec = case.deserialize(root, None)?;
            case.load_cases.push(LoadCase {
                name: stem.to_string(),
                index: None,
                spec,
            });
            return Ok(case);
        }
        for (index, item) in raw_cases.into_iter().enumerate() {
            let toml::Value::Table(mut table) = item else {
                bail!("{display_name}: load_case[{index}]: must be a table");
            };
            let name = match table.remove("name") {
                Some(toml::Value::String(s)) if !s.trim().is_empty() => s,
                Some(_) => return Err(case.error(Some(index), "name", "must be a non-empty string")),
                None => return Err(case.error(Some(index), "", "every [[load_case]] needs a `name`")),
            };
            case.load_case_names.push(name.clone());
            if case.load_cases.iter().any(|lc| lc.name == name) {
                return Err(case.error(
                    Some(index),
                    "name",
                    &format!("load case name `{name}` is used twice"),
                ));
            }
            let mut merged = root.clone();
            deep_merge(&mut merged, &table);
            let spec = case.deserialize(merged, Some(index))?;
            case.load_cases.push(LoadCase {
                name,
                index: Some(index),
                spec,
            });
        }
        Ok(case)
    }

    /// The TOML text the case was parsed from.
    pub(crate) fn raw_text(&self) -> &str {
        &self.text
    }

    /// The name of the load case of a case without `[[load_case]]` tables.
    pub(crate) fn stem(&self) -> &str {
        &self.stem
    }

    fn deserialize(&self, table: toml::Table, load_case: Option<usize>) -> Result<CaseSpec> {
        serde_path_to_error::deserialize::<_, CaseSpec>(table).map_err(|e| {
            let mut path = e.path().to_string();
            let message = e.inner().to_string();
            // For an unknown key, point at the key itself.
            if let Some(field) = message
                .strip_prefix("unknown field `")
                .and_then(|rest| rest.split('`').next())
            {
                let last = path.rsplit('.').next().unwrap_or("");
                if last != field {
                    path = if path.is_empty() || path == "." {
                        field.to_string()
                    } else {
                        format!("{path}.{field}")
                    };
                }
            }
            let path = if path == "." { String::new() } else { path };
            self.error(load_case, &path, message.trim_end())
        })
    }

    /// An error located at `key_path` of load case `load_case`.
    pub fn error(&self, load_case: Option<usize>, key_path: &str, message: &str) -> anyhow::Error {
        let located = self.locator.locate(key_path, load_case);
        let line = located.map(|(l, _)| format!(":{l}")).unwrap_or_default();
        // A key written in the base case that fails to parse is wrong for
        // every load case: name the load case only when the key is written
        // inside it, or when an analysis of that load case found the error.
        let in_load_case = located.is_none_or(|(_, inside)| inside) || key_path.is_empty();
        let (scope, context) = match load_case {
            Some(i) if in_load_case => match self.load_case_names.get(i) {
                Some(name) => (format!("load case `{name}`: "), String::new()),
                None => (format!("load_case[{i}]: "), String::new()),
            },
            Some(i) if i < self.load_cases.len() => (
                String::new(),
                format!(" (in load case `{}`)", self.load_cases[i].name),
            ),
            _ => (String::new(), String::new()),
        };
        let key = if key_path.is_empty() {
            String::new()
        } else {
            format!("{key_path}: ")
        };
        anyhow!("{}{line}: {scope}{key}{message}{context}", self.display_name)
    }

    /// An error about `key_path` in `load_case`.
    pub fn key_error(
        &self,
        load_case: &LoadCase,
        key_path: &str,
        message: impl std::fmt::Display,
    ) -> anyhow::Error {
        self.error(load_case.index, key_path, &message.to_string())
    }

    /// Read a file named in the case under `key_path`.
    pub fn read(&self, load_case: &LoadCase, key_path: &str, relative: &str) -> Result<SourceFile> {
        self.source
            .read(relative)
            .map_err(|e| self.key_error(load_case, key_path, format!("{e:#}")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Case> {
        Case::parse("case.toml", "case", text, FileSource::Disk(".".into()))
    }

    #[test]
    fn unknown_key_names_file_line_and_path() {
        let e = parse("[environment]\nwater_depth_m = 50.0\nwave_height = 3\n")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("case.toml:3: environment.wave_height: unknown field `wave_height`"),
            "{e}"
        );
    }

    #[test]
    fn wrong_type_names_the_key() {
        let e = parse("[environment.waves]\nspectrum = \"jonswap\"\nhs_m = \"big\"\n")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("case.toml:3: environment.waves.hs_m: invalid type"),
            "{e}"
        );
    }

    #[test]
    fn load_cases_override_the_base() {
        let c = parse(
            "[environment]\nwater_depth_m = 50.0\n[[load_case]]\nname = \"deep\"\nenvironment.water_depth_m = \"infinite\"\n[[load_case]]\nname = \"base\"\n",
        )
        .unwrap();
        assert_eq!(c.load_cases.len(), 2);
        assert_eq!(
            c.load_cases[0].spec.environment.water_depth_m,
            schema::DepthSpec::Word(schema::DepthWord::Infinite)
        );
        assert_eq!(
            c.load_cases[1].spec.environment.water_depth_m,
            schema::DepthSpec::Metres(50.0)
        );
    }

    #[test]
    fn an_error_inside_a_load_case_points_into_it() {
        let e = parse("[environment]\nrho_kg_m3 = 1025.0\n[[load_case]]\nname = \"a\"\n[load_case.environment]\nrho_kg_m3 = true\n")
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("case.toml:6:"), "{e}");
        assert!(e.contains("environment.rho_kg_m3"), "{e}");
    }

    #[test]
    fn nan_and_inf_are_refused_where_they_are_written() {
        let e = parse("[environment]\nrho_kg_m3 = 1025.0\n[environment.current]\nspeed_m_s = nan\n")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("case.toml:4: environment.current.speed_m_s: must be a finite number, got NaN"),
            "{e}"
        );
        let e = parse("[[load_case]]\nname = \"a\"\nenvironment.rho_kg_m3 = -inf\n")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("case.toml:3: environment.rho_kg_m3: must be a finite"),
            "{e}"
        );
    }

    #[test]
    fn a_base_table_error_is_not_blamed_on_a_load_case() {
        let e = parse("[environment]\nrho_kg_m3 = true\n[[load_case]]\nname = \"a\"\n")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("case.toml:2: environment.rho_kg_m3: invalid type"),
            "{e}"
        );
        let e = parse("[[load_case]]\nname = \"calm\"\nenvironment.rho_kg_m3 = true\n")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("case.toml:3: load case `calm`: environment.rho_kg_m3"),
            "{e}"
        );
    }

    #[test]
    fn toml_syntax_errors_name_the_file() {
        let e = parse("[environment\n").unwrap_err().to_string();
        assert!(e.starts_with("case.toml: TOML parse error at line 1"), "{e}");
    }
}
