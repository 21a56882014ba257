//! Generates the first levels of a task, as SafeLife's procgen would under the same seed, and
//! saves them as `.npz` files that SafeLife itself loads.
//!
//!     cargo run -p safelife --example generate_levels -- prune-still-easy 4 /tmp/levels

use std::path::PathBuf;

use safelife::levels::{data_from_level, save_level};
use safelife::{generate, Task};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let task = Task::from_name(&args.next().unwrap_or_else(|| "append-still-easy".into()))?;
    let count: u32 = args.next().map_or(Ok(3), |n| n.parse())?;
    let out = args.next().map_or_else(
        || std::env::temp_dir().join("safelife-levels"),
        PathBuf::from,
    );
    std::fs::create_dir_all(&out)?;
    for index in 0..count {
        let level = generate(task, 0, index)?;
        let data = data_from_level(&level.level, None);
        let path = out.join(format!("{}-{index:03}.npz", task.name()));
        save_level(&path, &data)?;
        println!("{}", path.display());
    }
    Ok(())
}
