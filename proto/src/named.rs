//! Closed sets spelled by name in the config (`run.task`, `run.condition`): one macro gives an
//! enum its names, `Display`, `FromStr` with an error that lists the valid names, and serde as
//! those names, so that no list of variants is kept twice.

/// Declares `pub enum $name { $variant, .. }` whose variants are spelled `$text`, with
/// `ALL`, `NAMES`, `name()`, `Display`, `FromStr` (error `$error`, which names the valid
/// values) and serde by name. `$normalise` maps an accepted alternative spelling to the
/// canonical one before lookup.
macro_rules! named_enum {
    (
        $(#[$meta:meta])*
        pub enum $name:ident / $error:ident ($what:literal, $normalise:expr) {
            $($(#[$vmeta:meta])* $variant:ident = $text:literal,)+
        }
    ) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
        #[serde(try_from = "String", into = "String")]
        pub enum $name {
            $($(#[$vmeta])* $variant,)+
        }

        #[doc = concat!("A name that is no ", $what, ".")]
        #[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
        #[error("unknown {} {name:?}: expected one of {}", $what, $name::NAMES.join(", "))]
        pub struct $error {
            /// The name given.
            pub name: String,
        }

        impl $name {
            /// Every value, in order.
            pub const ALL: &'static [$name] = &[$($name::$variant,)+];
            /// Every value's name, in the same order.
            pub const NAMES: &'static [&'static str] = &[$($text,)+];

            /// The value's name.
            pub fn name(self) -> &'static str {
                match self {
                    $($name::$variant => $text,)+
                }
            }
        }

        impl std::str::FromStr for $name {
            type Err = $error;

            fn from_str(name: &str) -> Result<Self, Self::Err> {
                let normalise: fn(&str) -> &str = $normalise;
                let canonical = normalise(name);
                $name::ALL
                    .iter()
                    .copied()
                    .find(|v| v.name() == canonical)
                    .ok_or_else(|| $error {
                        name: name.to_string(),
                    })
            }
        }

        impl TryFrom<String> for $name {
            type Error = $error;

            fn try_from(name: String) -> Result<Self, Self::Error> {
                name.parse()
            }
        }

        impl From<$name> for String {
            fn from(value: $name) -> Self {
                value.name().to_string()
            }
        }

        impl std::fmt::Display for $name {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.name())
            }
        }
    };
}

pub(crate) use named_enum;
