//! Seeded mutations of a valid URDF document, for robustness tests of the loader (a fuzzed
//! input corpus): dropped or duplicated elements and attributes, NaN / ±∞ / negative / absurd
//! numbers, cycles, unknown parents, renamed links and truncation.
//!
//! Each mutation reports its kind and the names of the elements it touched (the enclosing link
//! or joint, and any name it removed or introduced), so that a test can check that a rejection
//! names its culprit. Text-level and deterministic: the same `(xml, rng state)` always gives
//! the same mutant.

use rand::Rng;

/// What a mutation did.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum MutationKind {
    /// An element was removed (with its children).
    DropElement,
    /// An element was repeated right after itself.
    DuplicateElement,
    /// An attribute was removed.
    DropAttribute,
    /// An attribute was repeated in the same tag (not well-formed XML).
    DuplicateAttribute,
    /// A number became NaN, ±∞, its negative, 0 or text.
    BadNumber,
    /// A number was scaled by 1e6 … 1e300 (or 1e-300).
    AbsurdNumber,
    /// A joint's parent became the child of another joint (a cycle, or a valid re-rooting).
    Reparent,
    /// A joint's parent became a link that does not exist.
    UnknownParent,
    /// A link was renamed (its joints now name an unknown link).
    RenameLink,
    /// The document was cut at a random byte.
    Truncate,
}

impl MutationKind {
    /// Every kind, in declaration order.
    pub const ALL: [MutationKind; 10] = [
        MutationKind::DropElement,
        MutationKind::DuplicateElement,
        MutationKind::DropAttribute,
        MutationKind::DuplicateAttribute,
        MutationKind::BadNumber,
        MutationKind::AbsurdNumber,
        MutationKind::Reparent,
        MutationKind::UnknownParent,
        MutationKind::RenameLink,
        MutationKind::Truncate,
    ];
}

/// A mutated document.
#[derive(Clone, Debug, PartialEq)]
pub struct UrdfMutation {
    /// The mutated URDF text.
    pub xml: String,
    /// What was done.
    pub kind: MutationKind,
    /// Names of the links/joints the mutation touched (for checking error messages).
    pub culprits: Vec<String>,
}

/// Name of the link or joint whose element encloses byte `at` (the last `<link name=` or
/// `<joint name=` before it), if any.
fn enclosing_name(xml: &str, at: usize) -> Option<String> {
    let head = &xml[..at];
    let pos = [head.rfind("<link "), head.rfind("<joint ")]
        .into_iter()
        .flatten()
        .max()?;
    attribute_value(&xml[pos..], "name").map(str::to_string)
}

/// The value of `attr="..."` in the first tag of `s`.
fn attribute_value<'a>(s: &'a str, attr: &str) -> Option<&'a str> {
    let end = s.find('>')?;
    let tag = &s[..end];
    let key = format!(" {attr}=\"");
    let start = tag.find(&key)? + key.len();
    let len = tag[start..].find('"')?;
    Some(&tag[start..start + len])
}

/// Byte offsets of every start tag `<name ...` (not `</`, `<?`, `<!`).
fn start_tags(xml: &str) -> Vec<usize> {
    xml.match_indices('<')
        .map(|(i, _)| i)
        .filter(|&i| {
            xml[i + 1..]
                .chars()
                .next()
                .is_some_and(|c| c.is_ascii_alphabetic())
        })
        .collect()
}

/// The byte range of the element starting at `start` (to the end of its `/>` or closing tag).
fn element_range(xml: &str, start: usize) -> Option<(usize, usize)> {
    let rest = &xml[start + 1..];
    let name_len = rest.find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))?;
    let name = &rest[..name_len];
    let tag_end = start + xml[start..].find('>')?;
    if xml[..tag_end].ends_with('/') {
        return Some((start, tag_end + 1));
    }
    // nested elements of the same name do not occur in URDF
    let close = format!("</{name}>");
    let end = tag_end + xml[tag_end..].find(&close)? + close.len();
    Some((start, end))
}

/// Byte ranges `(start, end)` of every `key="value"` attribute.
fn attributes(xml: &str) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    for (eq, _) in xml.match_indices("=\"") {
        let Some(space) = xml[..eq].rfind(' ') else {
            continue;
        };
        let Some(len) = xml[eq + 2..].find('"') else {
            continue;
        };
        out.push((space + 1, eq + 2 + len + 1));
    }
    out
}

/// Byte ranges of every number inside an attribute value.
fn numbers(xml: &str) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    for (s, e) in attributes(xml) {
        let value_start = s + xml[s..e].find('"').map_or(0, |k| k + 1);
        let value = &xml[value_start..e - 1];
        let mut offset = 0;
        for token in value.split(' ') {
            if !token.is_empty() && token.parse::<f64>().is_ok() {
                out.push((value_start + offset, value_start + offset + token.len()));
            }
            offset += token.len() + 1;
        }
    }
    out
}

/// `(joint name, parent tag range of the link attribute value, child link name)` per joint.
fn joints(xml: &str) -> Vec<(String, (usize, usize), String)> {
    let mut out = Vec::new();
    for (pos, _) in xml.match_indices("<joint ") {
        let Some((s, e)) = element_range(xml, pos) else {
            continue;
        };
        let body = &xml[s..e];
        let (Some(name), Some(p), Some(c)) = (
            attribute_value(body, "name"),
            body.find("<parent "),
            body.find("<child "),
        ) else {
            continue;
        };
        let Some(child) = attribute_value(&body[c..], "link") else {
            continue;
        };
        let key = "link=\"";
        let Some(k) = body[p..].find(key) else {
            continue;
        };
        let vs = s + p + k + key.len();
        let Some(len) = xml[vs..].find('"') else {
            continue;
        };
        out.push((name.to_string(), (vs, vs + len), child.to_string()));
    }
    out
}

fn splice(xml: &str, (s, e): (usize, usize), with: &str) -> String {
    format!("{}{with}{}", &xml[..s], &xml[e..])
}

fn pick<T: Copy, R: Rng + ?Sized>(rng: &mut R, items: &[T]) -> Option<T> {
    (!items.is_empty()).then(|| items[rng.random_range(0..items.len())])
}

fn culprits_at(xml: &str, at: usize, extra: Option<&str>) -> Vec<String> {
    enclosing_name(xml, at)
        .into_iter()
        .chain(extra.map(str::to_string))
        .collect()
}

/// Element mutations: drop or duplicate a random element.
fn element<R: Rng + ?Sized>(xml: &str, rng: &mut R, duplicate: bool) -> Option<UrdfMutation> {
    let starts: Vec<usize> = start_tags(xml).into_iter().skip(1).collect(); // keep <robot>
    let start = pick(rng, &starts)?;
    let (s, e) = element_range(xml, start)?;
    let own = attribute_value(&xml[s..], "name");
    let mut culprits = culprits_at(xml, s + 1, own);
    // a dropped joint leaves its child a root, a dropped link leaves its joints dangling
    for tag in ["<parent ", "<child "] {
        if let Some(k) = xml[s..e].find(tag) {
            culprits.extend(attribute_value(&xml[s + k..e], "link").map(str::to_string));
        }
    }
    let (xml, kind) = if duplicate {
        (
            splice(xml, (e, e), &xml[s..e]),
            MutationKind::DuplicateElement,
        )
    } else {
        (splice(xml, (s, e), ""), MutationKind::DropElement)
    };
    Some(UrdfMutation {
        xml,
        kind,
        culprits,
    })
}

/// Attribute mutations: drop or duplicate a random attribute.
fn attribute<R: Rng + ?Sized>(xml: &str, rng: &mut R, duplicate: bool) -> Option<UrdfMutation> {
    let (s, e) = pick(rng, &attributes(xml))?;
    // the attribute's value may be a name (`link="FL_toe"`): it is touched too
    let value = xml[s..e].split('"').nth(1);
    let culprits = culprits_at(xml, s, value);
    let (xml, kind) = if duplicate {
        let copy = format!(" {}", &xml[s..e]);
        (splice(xml, (e, e), &copy), MutationKind::DuplicateAttribute)
    } else {
        (splice(xml, (s - 1, e), ""), MutationKind::DropAttribute)
    };
    Some(UrdfMutation {
        xml,
        kind,
        culprits,
    })
}

/// Number mutations: a bad value (NaN, ±∞, negative, 0, text) or an absurd magnitude.
fn number<R: Rng + ?Sized>(xml: &str, rng: &mut R, absurd: bool) -> Option<UrdfMutation> {
    let (s, e) = pick(rng, &numbers(xml))?;
    let x: f64 = xml[s..e].parse().ok()?;
    let with = if absurd {
        let scale = pick(rng, &[1e6, 1e9, 1e12, 1e100, 1e300, 1e-300])?;
        format!("{}", if x == 0.0 { scale } else { x * scale })
    } else {
        let bad = ["NaN", "nan", "inf", "-inf", "-1", "0", "1e400", "x"];
        match rng.random_range(0..bad.len() + 1) {
            k if k < bad.len() => bad[k].to_string(),
            _ => format!("{}", -x),
        }
    };
    let kind = if absurd {
        MutationKind::AbsurdNumber
    } else {
        MutationKind::BadNumber
    };
    Some(UrdfMutation {
        culprits: culprits_at(xml, s, None),
        xml: splice(xml, (s, e), &with),
        kind,
    })
}

/// Structure mutations: re-parent a joint onto another joint's child, or onto a missing link.
fn reparent<R: Rng + ?Sized>(xml: &str, rng: &mut R, unknown: bool) -> Option<UrdfMutation> {
    let js = joints(xml);
    let (name, range, _) = js.get(rng.random_range(0..js.len().max(1)))?.clone();
    let (with, kind) = if unknown {
        ("no_such_link".to_string(), MutationKind::UnknownParent)
    } else {
        let (_, _, child) = js.get(rng.random_range(0..js.len()))?.clone();
        (child, MutationKind::Reparent)
    };
    let old = xml[range.0..range.1].to_string();
    Some(UrdfMutation {
        xml: splice(xml, range, &with),
        kind,
        culprits: vec![name, with, old],
    })
}

/// Renames a random link (its `name` attribute only).
fn rename<R: Rng + ?Sized>(xml: &str, rng: &mut R) -> Option<UrdfMutation> {
    let links: Vec<usize> = xml.match_indices("<link ").map(|(i, _)| i).collect();
    let at = pick(rng, &links)?;
    let old = attribute_value(&xml[at..], "name")?.to_string();
    let key = "name=\"";
    let vs = at + xml[at..].find(key)? + key.len();
    let new = format!("{old}_renamed");
    Some(UrdfMutation {
        xml: splice(xml, (vs, vs + old.len()), &new),
        kind: MutationKind::RenameLink,
        culprits: vec![old, new],
    })
}

fn truncate<R: Rng + ?Sized>(xml: &str, rng: &mut R) -> Option<UrdfMutation> {
    let mut cut = rng.random_range(0..xml.len().max(1));
    while !xml.is_char_boundary(cut) {
        cut -= 1;
    }
    Some(UrdfMutation {
        culprits: culprits_at(xml, cut, None),
        xml: xml[..cut].to_string(),
        kind: MutationKind::Truncate,
    })
}

/// One random mutation of `xml` (kinds uniformly; `None` when the document offers nothing to
/// mutate for the drawn kind, e.g. no joints to re-parent).
pub fn mutate_urdf<R: Rng + ?Sized>(xml: &str, rng: &mut R) -> Option<UrdfMutation> {
    let kind = MutationKind::ALL[rng.random_range(0..MutationKind::ALL.len())];
    mutate_urdf_with(xml, kind, rng)
}

/// One mutation of the given kind.
pub fn mutate_urdf_with<R: Rng + ?Sized>(
    xml: &str,
    kind: MutationKind,
    rng: &mut R,
) -> Option<UrdfMutation> {
    match kind {
        MutationKind::DropElement => element(xml, rng, false),
        MutationKind::DuplicateElement => element(xml, rng, true),
        MutationKind::DropAttribute => attribute(xml, rng, false),
        MutationKind::DuplicateAttribute => attribute(xml, rng, true),
        MutationKind::BadNumber => number(xml, rng, false),
        MutationKind::AbsurdNumber => number(xml, rng, true),
        MutationKind::Reparent => reparent(xml, rng, false),
        MutationKind::UnknownParent => reparent(xml, rng, true),
        MutationKind::RenameLink => rename(xml, rng),
        MutationKind::Truncate => truncate(xml, rng),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    const DOC: &str = r#"<robot name="r"><link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link><link name="b"/><joint name="j" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0 0 0.5"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>"#;

    #[test]
    fn every_kind_mutates_and_is_deterministic() {
        for kind in MutationKind::ALL {
            let m1 = mutate_urdf_with(DOC, kind, &mut ChaCha8Rng::seed_from_u64(3));
            let m2 = mutate_urdf_with(DOC, kind, &mut ChaCha8Rng::seed_from_u64(3));
            let m = m1.unwrap_or_else(|| panic!("{kind:?} found nothing to mutate"));
            assert_eq!(Some(&m), m2.as_ref(), "{kind:?}");
            assert_eq!(m.kind, kind);
            assert_ne!(m.xml, DOC, "{kind:?} changed nothing");
        }
    }

    #[test]
    fn unknown_parent_names_the_joint() {
        let m = mutate_urdf_with(
            DOC,
            MutationKind::UnknownParent,
            &mut ChaCha8Rng::seed_from_u64(0),
        )
        .unwrap();
        assert!(m.xml.contains(r#"<parent link="no_such_link"/>"#));
        assert!(m.culprits.contains(&"j".to_string()));
    }
}
