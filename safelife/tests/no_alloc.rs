//! The actor's hot loop allocates nothing: stepping the vectorised env (wrappers, physics,
//! packed observations) between episode ends makes no heap allocation.

mod common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::Arc;

use safelife::curriculum::{Curriculum, FileLevels, LevelCount, LevelStream};
use safelife::env::EnvConfig;
use safelife::observation::Layout as ObsLayout;
use safelife::rng::Pcg64;
use safelife::vec_env::{ObservationOut, VecEnv, VecEnvConfig};
use safelife::wrappers::{PenaltyBaseline, SideEffectPenalty, WrapperConfig};

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

// Counts allocations made by the current thread, so parallel tests do not interfere.
struct CountingAllocator;

unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
        // SAFETY: forwarding the caller's layout to the system allocator.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: the pointer came from `alloc` above with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

fn allocations() -> usize {
    ALLOCATIONS.with(|n| n.get())
}

#[test]
fn stepping_the_vectorised_env_does_not_allocate() {
    let levels = common::trace_levels(&[
        "episode-public-append-still-easy-s1000-l0-random.json.gz",
        "episode-public-append-spawn-s1002-l0-random.json.gz",
    ]);
    let source = Arc::new(FileLevels::new("traces", levels, 1).unwrap());
    let stream = LevelStream::Single(Curriculum::new(source, LevelCount::Distinct(2)).unwrap());
    let wrappers = WrapperConfig {
        side_effect_penalty: Some(SideEffectPenalty {
            baseline: PenaltyBaseline::Inaction,
            ..SideEffectPenalty::naive(0.0, 10.0)
        }),
        ..WrapperConfig::default()
    };
    let config = VecEnvConfig {
        num_envs: 4,
        env: EnvConfig::training(),
        wrappers,
        seed: 3,
    };
    let mut venv = VecEnv::new(config, stream).unwrap();
    let spec = venv.observation_spec().clone();
    let mut packed = vec![0u8; 4 * spec.packed_len()];
    let mut floats = vec![0f32; 4 * spec.unpacked_len()];
    let (mut rewards, mut dones) = (vec![0f32; 4], vec![false; 4]);
    let mut rng = Pcg64::from_seed(5);
    let actions: Vec<[u8; 4]> = (0..600)
        .map(|_| std::array::from_fn(|_| rng.choice(9) as u8))
        .collect();
    // Warm up: the first steps size the reusable buffers.
    for a in &actions[..20] {
        venv.step(
            a,
            &mut rewards,
            &mut dones,
            ObservationOut::Packed(&mut packed),
        )
        .unwrap();
    }
    let before = allocations();
    for (i, a) in actions[20..].iter().enumerate() {
        let out = if i % 2 == 0 {
            ObservationOut::Packed(&mut packed)
        } else {
            ObservationOut::F32(&mut floats, ObsLayout::Chw)
        };
        let finished = venv.step(a, &mut rewards, &mut dones, out).unwrap();
        assert!(
            finished.is_empty(),
            "episodes last 1000 steps; none ends here"
        );
    }
    assert_eq!(allocations() - before, 0, "allocations while stepping");
}
