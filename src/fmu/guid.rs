//! The GUID of a model: a hash of its variable table, so that it changes whenever the
//! interface does (FMI 2.0 section 2.2.1: the GUID must identify the interface).

use crate::codec::{fnv1a, FNV1A_OFFSET};
use crate::model::ModelInfo;
use std::fmt::{self, Write};

/// The interface as text: what the GUID (FMI 2.0) and the instantiationToken (FMI 3.0) are
/// computed from. Any change of a name, value reference, type, causality, variability,
/// initial, start, range or unit changes it, and so does one of the declared feedthrough
/// (the ModelStructure's dependencies) or of the early-return capability.
pub fn interface_text(info: &ModelInfo) -> String {
    let mut s = String::new();
    let _ = write_interface(info, &mut s);
    s
}

/// Writes [`interface_text`] to `out`.
fn write_interface(info: &ModelInfo, out: &mut impl Write) -> fmt::Result {
    writeln!(out, "{}", info.model_identifier)?;
    for (vr, v) in info.variables.iter().enumerate() {
        writeln!(
            out,
            "{vr}|{}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}",
            v.name, v.kind, v.causality, v.variability, v.initial, v.start, v.min, v.max, v.unit
        )?;
    }
    for f in info.feedthrough {
        writeln!(
            out,
            "feedthrough|{:?}|{:?}|{:?}",
            f.mode, f.outputs, f.inputs
        )?;
    }
    writeln!(out, "returns_early|{}", info.returns_early)
}

/// The two FNV-1a hashes of the GUID, fed the interface text as it is written (the same
/// values as [`fnv1a`] of the whole text, without building it: the GUID is computed at
/// every instantiation).
struct TwoHashes {
    a: u64,
    b: u64,
}

impl Write for TwoHashes {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        self.a = fnv1a(s.as_bytes(), self.a);
        self.b = fnv1a(s.as_bytes(), self.b);
        Ok(())
    }
}

/// GUID derived from the variable table, so it changes when the interface does.
pub fn guid(info: &ModelInfo) -> String {
    let mut h = TwoHashes {
        a: FNV1A_OFFSET,
        b: 0x84222325_cbf29ce4,
    };
    let _ = write_interface(info, &mut h);
    let (a, b) = (h.a, h.b);
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        (a >> 32) as u32,
        (a >> 16) as u16,
        a as u16,
        (b >> 48) as u16,
        b & 0xffff_ffff_ffff
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::variables::Var;

    #[test]
    fn guid_changes_with_the_interface() {
        let info = crate::models::all()[0];
        let g = guid(info);
        assert_eq!(g.len(), 38);
        let mut vars: Vec<Var> = info.variables.to_vec();
        vars[1].max = Some(vars[1].max.unwrap_or(0.0) + 1.0);
        let leaked: &'static [Var] = Box::leak(vars.into_boxed_slice());
        let changed = ModelInfo {
            variables: leaked,
            ..*info
        };
        assert_ne!(guid(&changed), g);
    }

    /// The GUID is the two hashes of the whole interface text (as it was computed before
    /// the hashes were fed the text piece by piece).
    #[test]
    fn guid_hashes_the_interface_text() {
        for info in crate::models::all() {
            let t = interface_text(info);
            let a = fnv1a(t.as_bytes(), FNV1A_OFFSET);
            let b = fnv1a(t.as_bytes(), 0x84222325_cbf29ce4);
            let expected = format!(
                "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
                (a >> 32) as u32,
                (a >> 16) as u16,
                a as u16,
                (b >> 48) as u16,
                b & 0xffff_ffff_ffff
            );
            assert_eq!(guid(info), expected, "{}", info.model_identifier);
        }
    }
}
