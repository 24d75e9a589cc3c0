//! The files of the talk's library (`import ".../dual.asy"`): which part of the built-in table
//! each binds, for the checker's imports and the reference.

use crate::types::Type;

/// One file of the talk's library.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TalkModule {
    Dual,
    Quaternion,
    DualQuaternion,
}

impl TalkModule {
    pub const ALL: [TalkModule; 3] = [
        TalkModule::Dual,
        TalkModule::Quaternion,
        TalkModule::DualQuaternion,
    ];

    /// The module a file name stands for (`dual.asy`, …), whatever directory it is in.
    pub fn from_path(path: &str) -> Option<TalkModule> {
        let name = path.rsplit(['/', '\\']).next().unwrap_or(path);
        Some(match name {
            "dual.asy" => TalkModule::Dual,
            "quaternion.asy" => TalkModule::Quaternion,
            "dualquaternion.asy" => TalkModule::DualQuaternion,
            _ => return None,
        })
    }

    pub fn file_name(self) -> &'static str {
        match self {
            TalkModule::Dual => "dual.asy",
            TalkModule::Quaternion => "quaternion.asy",
            TalkModule::DualQuaternion => "dualquaternion.asy",
        }
    }

    /// The heading of the module's section in the built-in table.
    pub fn section(self) -> &'static str {
        match self {
            TalkModule::Dual => "The talk's library: dual.asy",
            TalkModule::Quaternion => "The talk's library: quaternion.asy",
            TalkModule::DualQuaternion => "The talk's library: dualquaternion.asy",
        }
    }

    /// The module whose section has this heading.
    pub fn of_section(section: &str) -> Option<TalkModule> {
        Self::ALL.into_iter().find(|m| m.section() == section)
    }

    /// The modules an import of this one brings: dualquaternion.asy imports the other two.
    pub fn brings(self) -> &'static [TalkModule] {
        match self {
            TalkModule::Dual => &[TalkModule::Dual],
            TalkModule::Quaternion => &[TalkModule::Quaternion],
            TalkModule::DualQuaternion => &TalkModule::ALL,
        }
    }

    /// The library's struct name for the DQ type it stands for.
    pub fn type_name(self) -> (&'static str, Type) {
        match self {
            TalkModule::Dual => ("Dual", Type::Dual),
            TalkModule::Quaternion => ("Quaternion", Type::Quat),
            TalkModule::DualQuaternion => ("DualQuaternion", Type::DualQuat),
        }
    }

    /// A bit for sets of modules.
    pub fn bit(self) -> u8 {
        1 << (self as u8)
    }
}
