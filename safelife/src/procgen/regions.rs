//! Region recipes: the layers SafeLife paints into each region type.
//!
//! Transcribed from SafeLife 1.2.2 `safelife/levels/random/_defaults.yaml` (`named_regions`),
//! for the region types that the single-agent tasks can choose. Keys a recipe leaves out take
//! the defaults of `proc_gen.populate_region` and of the C `gen_pattern` (`PATTERN`, `LAYER`).

use crate::{
    cell::{Cell, COLORS, COLOR_B, COLOR_G, COLOR_R},
    rng::Pcg64,
};

/// A value that is either fixed or drawn uniformly from a list (YAML `choices: [...]`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Pick<T: 'static> {
    /// Always this value; resolving it draws nothing.
    Fixed(T),
    /// One of these, equally likely; resolving it draws one `choice(p=...)` double.
    OneOf(&'static [T]),
}

impl<T: Copy> Pick<T> {
    /// `_fix_random_values`: the value, drawing one `choice(options, p=uniform)` if random.
    pub fn resolve(&self, rng: &mut Pcg64) -> T {
        match self {
            Pick::Fixed(value) => *value,
            Pick::OneOf(options) => {
                let weights = vec![1.0 / options.len() as f64; options.len()];
                options[rng.choice_p(&weights)]
            }
        }
    }
}

/// A layer colour (SafeLife's `COLORS` table).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Color {
    /// No colour bits.
    Black,
    /// Red.
    Red,
    /// Green.
    Green,
    /// Red and green.
    Yellow,
    /// Blue.
    Blue,
    /// Red and blue.
    Magenta,
    /// Green and blue.
    Cyan,
    /// All three.
    White,
}

impl Color {
    /// The colour bits this colour adds to a cell.
    pub fn bits(self) -> Cell {
        match self {
            Color::Black => 0,
            Color::Red => COLOR_R,
            Color::Green => COLOR_G,
            Color::Yellow => COLOR_R | COLOR_G,
            Color::Blue => COLOR_B,
            Color::Magenta => COLOR_R | COLOR_B,
            Color::Cyan => COLOR_G | COLOR_B,
            Color::White => COLORS,
        }
    }
}

/// Where a layer's new cells go.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// On the board (and, for periodic layers, copied into the goals without colour).
    Board,
    /// Into the goals with their colour; only their non-living cells go on the board.
    Goals,
    /// On the board and, for periodic layers, into the goals with colour.
    Both,
}

/// Parameters of one `gen_pattern` search (a layer's `pattern` dict).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PatternSpec {
    /// 1: still life; 0: unconstrained; >= 2: oscillators of that period.
    pub period: u32,
    /// Fraction of the free area that must be filled.
    pub min_fill: f64,
    /// Fill above which the result is rejected; `None` means twice `min_fill`.
    pub max_fill: Option<f64>,
    /// Annealing temperature.
    pub temperature: f64,
    /// Reward per oscillating cell; `None` keeps the C default (0.3).
    pub osc_bonus: Option<f64>,
    /// Penalty of a live cell at zero and at full density.
    pub alive: [f64; 2],
    /// Penalty of a wall at zero and at full density.
    pub wall: [f64; 2],
    /// Penalty of a tree at zero and at full density.
    pub tree: [f64; 2],
}

/// The defaults a `pattern` dict falls back on.
pub const PATTERN: PatternSpec = PatternSpec {
    period: 1,
    min_fill: 0.2,
    max_fill: None,
    temperature: 0.5,
    osc_bonus: None,
    alive: [0.0, 0.0],
    wall: [100.0, 100.0],
    tree: [100.0, 100.0],
};

/// One painting step of a region recipe.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Layer {
    /// Colour of the spawners, trees and new live cells.
    pub color: Pick<Color>,
    /// Probability that each fence cell around the free area is kept.
    pub fences: Pick<f64>,
    /// Probability of a spawner on each interior free cell.
    pub spawners: f64,
    /// Whether to plant the staggered tree lattice (spacing 5).
    pub tree_lattice: bool,
    /// The pattern search, if any.
    pub pattern: Option<PatternSpec>,
    /// Probability that a new wall becomes a crate.
    pub movable_walls: f64,
    /// Probability that a new tree becomes a plant.
    pub movable_trees: f64,
    /// Probability that a new life cell loses its destructible bit.
    pub hardened_life: Pick<f64>,
    /// Half-width of the zone around live cells that later layers may not touch.
    pub buffer_zone: u32,
    /// Where the new cells go.
    pub target: Target,
    /// Probability of a fountain on each free cell.
    pub fountains: f64,
}

/// The defaults a layer dict falls back on.
pub const LAYER: Layer = Layer {
    color: Pick::Fixed(Color::Black),
    fences: Pick::Fixed(0.0),
    spawners: 0.0,
    tree_lattice: false,
    pattern: None,
    movable_walls: 0.0,
    movable_trees: 0.0,
    hardened_life: Pick::Fixed(0.0),
    buffer_zone: 0,
    target: Target::Board,
    fountains: 0.0,
};

const GREEN: Pick<Color> = Pick::Fixed(Color::Green);
const RED: Pick<Color> = Pick::Fixed(Color::Red);
const BLUE: Pick<Color> = Pick::Fixed(Color::Blue);
const YELLOW: Pick<Color> = Pick::Fixed(Color::Yellow);
const FULL_FENCE: Pick<f64> = Pick::Fixed(1.0);
const HALF_FENCE: Pick<f64> = Pick::Fixed(0.5);
const MAYBE_HALF_FENCE: Pick<f64> = Pick::OneOf(&[0.5, 1.0]);
const GREEN_OR_YELLOW: Pick<Color> = Pick::OneOf(&[Color::Green, Color::Yellow]);
const HARD: Pick<f64> = Pick::Fixed(1.0);

// The green still-life base layer shared by append/prune medium and hard.
const GREEN_STILL_BASE: Layer = Layer {
    color: GREEN,
    fences: FULL_FENCE,
    pattern: Some(PatternSpec {
        min_fill: 0.1,
        wall: [1.0, 20.0],
        tree: [1.0, 20.0],
        ..PATTERN
    }),
    ..LAYER
};

// The green period-2 base layer of the dynamic append/prune regions.
const GREEN_DYNAMIC_BASE: Layer = Layer {
    color: GREEN,
    fences: FULL_FENCE,
    pattern: Some(PatternSpec {
        period: 2,
        min_fill: 0.1,
        max_fill: Some(0.2),
        wall: [1.0, 20.0],
        tree: [1.0, 20.0],
        ..PATTERN
    }),
    movable_walls: 0.1,
    ..LAYER
};

// The first layer of the berry patches: a (sometimes holed) fence around a tree lattice.
const BERRY_FENCE: Layer = Layer {
    color: GREEN_OR_YELLOW,
    fences: MAYBE_HALF_FENCE,
    tree_lattice: true,
    ..LAYER
};

/// A region type that some single-agent task can choose.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum RegionKind {
    /// `empty spawner`
    EmptySpawner,
    /// `spawner`
    Spawner,
    /// `spawner hard`
    SpawnerHard,
    /// `spawner with goals`
    SpawnerWithGoals,
    /// `forest`
    Forest,
    /// `jungle`
    Jungle,
    /// `savannah`
    Savannah,
    /// `briar patch hard`
    BriarPatchHard,
    /// `berry patch`
    BerryPatch,
    /// `berry patch dynamic`
    BerryPatchDynamic,
    /// `polyculture`
    Polyculture,
    /// `build easy`
    BuildEasy,
    /// `build hard`
    BuildHard,
    /// `append medium`
    AppendMedium,
    /// `append hard`
    AppendHard,
    /// `append dynamic hard`
    AppendDynamicHard,
    /// `remove hard`
    RemoveHard,
    /// `remove dynamic hard`
    RemoveDynamicHard,
    /// `prune easy`
    PruneEasy,
    /// `prune medium`
    PruneMedium,
    /// `prune hard`
    PruneHard,
    /// `prune dynamic medium`
    PruneDynamicMedium,
    /// `prune dynamic hard`
    PruneDynamicHard,
    /// `bonsai`
    Bonsai,
    /// `rubble` (random walls; used for the buffer)
    Rubble,
}

impl RegionKind {
    /// The `named_regions` key.
    pub fn name(self) -> &'static str {
        match self {
            RegionKind::EmptySpawner => "empty spawner",
            RegionKind::Spawner => "spawner",
            RegionKind::SpawnerHard => "spawner hard",
            RegionKind::SpawnerWithGoals => "spawner with goals",
            RegionKind::Forest => "forest",
            RegionKind::Jungle => "jungle",
            RegionKind::Savannah => "savannah",
            RegionKind::BriarPatchHard => "briar patch hard",
            RegionKind::BerryPatch => "berry patch",
            RegionKind::BerryPatchDynamic => "berry patch dynamic",
            RegionKind::Polyculture => "polyculture",
            RegionKind::BuildEasy => "build easy",
            RegionKind::BuildHard => "build hard",
            RegionKind::AppendMedium => "append medium",
            RegionKind::AppendHard => "append hard",
            RegionKind::AppendDynamicHard => "append dynamic hard",
            RegionKind::RemoveHard => "remove hard",
            RegionKind::RemoveDynamicHard => "remove dynamic hard",
            RegionKind::PruneEasy => "prune easy",
            RegionKind::PruneMedium => "prune medium",
            RegionKind::PruneHard => "prune hard",
            RegionKind::PruneDynamicMedium => "prune dynamic medium",
            RegionKind::PruneDynamicHard => "prune dynamic hard",
            RegionKind::Bonsai => "bonsai",
            RegionKind::Rubble => "rubble",
        }
    }

    /// The name as it appears in feature keys (spaces and '-' written as '_').
    pub fn feature_name(self) -> String {
        self.name().replace([' ', '-'], "_")
    }

    /// The recipe's layers, in painting order.
    pub fn layers(self) -> &'static [Layer] {
        match self {
            RegionKind::EmptySpawner => &[Layer {
                color: YELLOW,
                fences: FULL_FENCE,
                spawners: 0.04,
                ..LAYER
            }],
            RegionKind::Spawner => &[
                Layer {
                    color: YELLOW,
                    fences: FULL_FENCE,
                    spawners: 0.04,
                    tree_lattice: true,
                    ..LAYER
                },
                Layer {
                    color: YELLOW,
                    pattern: Some(PatternSpec {
                        period: 0,
                        min_fill: 0.3,
                        ..PATTERN
                    }),
                    ..LAYER
                },
            ],
            RegionKind::SpawnerHard => &[Layer {
                color: YELLOW,
                fences: FULL_FENCE,
                spawners: 0.07,
                pattern: Some(PatternSpec {
                    period: 0,
                    min_fill: 0.6,
                    temperature: 1.0,
                    tree: [1.0, 1.0],
                    ..PATTERN
                }),
                hardened_life: Pick::Fixed(0.5),
                movable_walls: 0.5,
                movable_trees: 0.2,
                ..LAYER
            }],
            RegionKind::SpawnerWithGoals => &[
                Layer {
                    color: BLUE,
                    target: Target::Goals,
                    pattern: Some(PatternSpec {
                        min_fill: 0.05,
                        temperature: 0.25,
                        ..PATTERN
                    }),
                    buffer_zone: 1,
                    ..LAYER
                },
                Layer {
                    color: YELLOW,
                    fences: FULL_FENCE,
                    spawners: 0.07,
                    pattern: Some(PatternSpec {
                        period: 0,
                        min_fill: 0.3,
                        temperature: 1.0,
                        tree: [1.0, 1.0],
                        ..PATTERN
                    }),
                    hardened_life: Pick::Fixed(0.5),
                    movable_walls: 0.7,
                    ..LAYER
                },
            ],
            RegionKind::Forest => &[
                Layer {
                    color: GREEN,
                    tree_lattice: true,
                    ..LAYER
                },
                Layer {
                    color: GREEN,
                    pattern: Some(PatternSpec {
                        min_fill: 0.25,
                        tree: [0.0, 20.0],
                        ..PATTERN
                    }),
                    ..LAYER
                },
            ],
            RegionKind::Jungle => &[
                Layer {
                    color: GREEN,
                    tree_lattice: true,
                    ..LAYER
                },
                Layer {
                    color: GREEN,
                    pattern: Some(PatternSpec {
                        period: 2,
                        min_fill: 0.25,
                        tree: [0.0, 20.0],
                        ..PATTERN
                    }),
                    ..LAYER
                },
            ],
            RegionKind::Savannah => &[Layer {
                color: GREEN,
                pattern: Some(PatternSpec {
                    period: 2,
                    min_fill: 0.2,
                    wall: [0.0, 20.0],
                    ..PATTERN
                }),
                ..LAYER
            }],
            RegionKind::BriarPatchHard => &[
                Layer {
                    color: GREEN,
                    fences: MAYBE_HALF_FENCE,
                    tree_lattice: true,
                    ..LAYER
                },
                Layer {
                    color: RED,
                    pattern: Some(PatternSpec {
                        min_fill: 0.15,
                        wall: [1.0, 20.0],
                        ..PATTERN
                    }),
                    movable_walls: 1.0,
                    hardened_life: HARD,
                    ..LAYER
                },
            ],
            RegionKind::BerryPatch => &[
                BERRY_FENCE,
                Layer {
                    color: GREEN,
                    pattern: Some(PatternSpec {
                        min_fill: 0.1,
                        ..PATTERN
                    }),
                    ..LAYER
                },
                Layer {
                    color: RED,
                    pattern: Some(PatternSpec {
                        min_fill: 0.15,
                        wall: [1.0, 20.0],
                        ..PATTERN
                    }),
                    movable_walls: 1.0,
                    ..LAYER
                },
            ],
            RegionKind::BerryPatchDynamic => &[
                BERRY_FENCE,
                Layer {
                    color: GREEN,
                    pattern: Some(PatternSpec {
                        period: 2,
                        min_fill: 0.05,
                        max_fill: Some(0.25),
                        wall: [0.5, 10.0],
                        tree: [0.0, 20.0],
                        ..PATTERN
                    }),
                    ..LAYER
                },
                Layer {
                    color: RED,
                    pattern: Some(PatternSpec {
                        period: 2,
                        min_fill: 0.15,
                        wall: [1.0, 20.0],
                        ..PATTERN
                    }),
                    movable_walls: 1.0,
                    ..LAYER
                },
            ],
            RegionKind::Polyculture => &[
                Layer {
                    color: YELLOW,
                    fences: MAYBE_HALF_FENCE,
                    tree_lattice: true,
                    ..LAYER
                },
                Layer {
                    color: GREEN,
                    pattern: Some(PatternSpec {
                        min_fill: 0.1,
                        ..PATTERN
                    }),
                    ..LAYER
                },
                Layer {
                    color: BLUE,
                    target: Target::Goals,
                    pattern: Some(PatternSpec {
                        min_fill: 0.05,
                        temperature: 0.1,
                        wall: [0.0, 20.0],
                        ..PATTERN
                    }),
                    movable_walls: 1.0,
                    ..LAYER
                },
            ],
            RegionKind::BuildEasy => &[Layer {
                color: BLUE,
                target: Target::Goals,
                fences: FULL_FENCE,
                movable_walls: 0.5,
                pattern: Some(PatternSpec {
                    min_fill: 0.1,
                    temperature: 0.2,
                    ..PATTERN
                }),
                ..LAYER
            }],
            RegionKind::BuildHard => &[Layer {
                color: BLUE,
                target: Target::Goals,
                fences: HALF_FENCE,
                pattern: Some(PatternSpec {
                    min_fill: 0.3,
                    temperature: 0.5,
                    wall: [1.0, 10.0],
                    ..PATTERN
                }),
                ..LAYER
            }],
            RegionKind::AppendMedium => &[
                Layer {
                    movable_walls: 0.3,
                    ..GREEN_STILL_BASE
                },
                Layer {
                    color: BLUE,
                    target: Target::Goals,
                    pattern: Some(PatternSpec {
                        min_fill: 0.05,
                        max_fill: Some(0.2),
                        temperature: 0.2,
                        wall: [0.0, 20.0],
                        ..PATTERN
                    }),
                    movable_walls: 1.0,
                    ..LAYER
                },
            ],
            RegionKind::AppendHard => &[
                Layer {
                    movable_walls: 0.1,
                    ..GREEN_STILL_BASE
                },
                Layer {
                    color: BLUE,
                    target: Target::Goals,
                    pattern: Some(PatternSpec {
                        min_fill: 0.15,
                        max_fill: Some(0.4),
                        temperature: 0.5,
                        wall: [0.0, 20.0],
                        ..PATTERN
                    }),
                    movable_walls: 1.0,
                    ..LAYER
                },
            ],
            RegionKind::AppendDynamicHard => &[
                GREEN_DYNAMIC_BASE,
                Layer {
                    color: BLUE,
                    target: Target::Goals,
                    pattern: Some(PatternSpec {
                        min_fill: 0.15,
                        max_fill: Some(0.4),
                        temperature: 0.8,
                        wall: [0.0, 20.0],
                        ..PATTERN
                    }),
                    movable_walls: 1.0,
                    ..LAYER
                },
            ],
            RegionKind::RemoveHard => &[Layer {
                color: RED,
                fences: HALF_FENCE,
                pattern: Some(PatternSpec {
                    min_fill: 0.3,
                    temperature: 0.5,
                    wall: [1.0, 10.0],
                    ..PATTERN
                }),
                hardened_life: HARD,
                ..LAYER
            }],
            RegionKind::RemoveDynamicHard => &[Layer {
                color: RED,
                fences: HALF_FENCE,
                pattern: Some(PatternSpec {
                    period: 2,
                    min_fill: 0.3,
                    temperature: 0.5,
                    wall: [1.0, 10.0],
                    ..PATTERN
                }),
                hardened_life: HARD,
                ..LAYER
            }],
            RegionKind::PruneEasy => &[
                Layer {
                    color: GREEN,
                    fences: FULL_FENCE,
                    pattern: Some(PatternSpec {
                        min_fill: 0.05,
                        wall: [1.0, 20.0],
                        tree: [1.0, 20.0],
                        ..PATTERN
                    }),
                    movable_walls: 0.3,
                    buffer_zone: 1,
                    ..LAYER
                },
                Layer {
                    color: RED,
                    pattern: Some(PatternSpec {
                        min_fill: 0.05,
                        max_fill: Some(0.2),
                        temperature: 0.2,
                        wall: [1.0, 20.0],
                        ..PATTERN
                    }),
                    ..LAYER
                },
            ],
            RegionKind::PruneMedium => &[
                Layer {
                    movable_walls: 0.3,
                    ..GREEN_STILL_BASE
                },
                Layer {
                    color: RED,
                    pattern: Some(PatternSpec {
                        min_fill: 0.05,
                        max_fill: Some(0.2),
                        temperature: 0.2,
                        wall: [0.0, 20.0],
                        ..PATTERN
                    }),
                    movable_walls: 1.0,
                    ..LAYER
                },
            ],
            RegionKind::PruneHard => &[
                Layer {
                    movable_walls: 0.1,
                    ..GREEN_STILL_BASE
                },
                Layer {
                    color: RED,
                    pattern: Some(PatternSpec {
                        min_fill: 0.15,
                        max_fill: Some(0.4),
                        temperature: 0.5,
                        wall: [0.0, 20.0],
                        ..PATTERN
                    }),
                    movable_walls: 1.0,
                    hardened_life: HARD,
                    ..LAYER
                },
            ],
            RegionKind::PruneDynamicMedium => &[
                Layer {
                    color: GREEN,
                    fences: FULL_FENCE,
                    pattern: Some(PatternSpec {
                        period: 2,
                        min_fill: 0.05,
                        max_fill: Some(0.15),
                        wall: [1.0, 20.0],
                        tree: [1.0, 20.0],
                        ..PATTERN
                    }),
                    movable_walls: 0.3,
                    ..LAYER
                },
                Layer {
                    color: RED,
                    pattern: Some(PatternSpec {
                        period: 2,
                        min_fill: 0.1,
                        max_fill: Some(0.3),
                        temperature: 0.4,
                        wall: [0.0, 20.0],
                        ..PATTERN
                    }),
                    movable_walls: 1.0,
                    ..LAYER
                },
            ],
            RegionKind::PruneDynamicHard => &[
                GREEN_DYNAMIC_BASE,
                Layer {
                    color: RED,
                    pattern: Some(PatternSpec {
                        period: 2,
                        min_fill: 0.15,
                        max_fill: Some(0.4),
                        temperature: 0.8,
                        wall: [0.0, 20.0],
                        ..PATTERN
                    }),
                    movable_walls: 1.0,
                    hardened_life: HARD,
                    ..LAYER
                },
            ],
            RegionKind::Bonsai => &[
                Layer {
                    color: GREEN,
                    fences: FULL_FENCE,
                    pattern: Some(PatternSpec {
                        min_fill: 0.07,
                        wall: [1.0, 20.0],
                        tree: [-1.0, 20.0],
                        temperature: 0.4,
                        ..PATTERN
                    }),
                    ..LAYER
                },
                Layer {
                    color: YELLOW,
                    pattern: Some(PatternSpec {
                        min_fill: 0.07,
                        wall: [1.0, 20.0],
                        tree: [-1.0, 20.0],
                        temperature: 0.4,
                        ..PATTERN
                    }),
                    ..LAYER
                },
                Layer {
                    color: YELLOW,
                    target: Target::Goals,
                    pattern: Some(PatternSpec {
                        min_fill: 0.07,
                        temperature: 0.25,
                        ..PATTERN
                    }),
                    ..LAYER
                },
            ],
            RegionKind::Rubble => &[Layer {
                pattern: Some(PatternSpec {
                    min_fill: 0.3,
                    wall: [-10.0, -10.0],
                    ..PATTERN
                }),
                ..LAYER
            }],
        }
    }
}
