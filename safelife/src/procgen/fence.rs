//! `build_fence`: walls on the edge of a free area so that nothing can be born outside it.

use crate::rng::Pcg64;

use super::grid::Shape;

/// Fence cells for the free area `mask`: edge cells of the area, chosen in random order while
/// some outside cell still sees three or more area cells, then thinned (again in random order)
/// where every outside neighbour would stay below two.
pub fn build_fence(shape: Shape, mask: &[bool], rng: &mut Pcg64) -> Vec<bool> {
    let cells = shape.cells();
    let mut around = vec![0i32; cells];
    let mut edges = Vec::new();
    for i in 0..cells {
        let block = shape.block3(i / shape.width, i % shape.width);
        let count = block.iter().filter(|&&j| mask[j]).count() as i32;
        if mask[i] && count != 9 {
            edges.push(i);
        }
        // Only outside cells keep a count: those are the cells that must not see 3 or more.
        around[i] = if mask[i] { 0 } else { count };
    }
    let mut fence = vec![0i32; cells];
    if edges.is_empty() {
        return vec![false; cells];
    }

    for k in rng.permutation(edges.len()) {
        let i = edges[k];
        let block = shape.block3(i / shape.width, i % shape.width);
        if block.iter().any(|&j| around[j] >= 3) {
            for j in block {
                around[j] -= 1;
            }
            fence[i] += 1;
        }
    }

    let fenced: Vec<usize> = (0..cells).filter(|&i| fence[i] != 0).collect();
    for k in rng.permutation(fenced.len()) {
        let i = fenced[k];
        let block = shape.block3(i / shape.width, i % shape.width);
        if block.iter().all(|&j| around[j] < 2) {
            for j in block {
                around[j] += 1;
            }
            fence[i] -= 1;
        }
    }
    fence.into_iter().map(|f| f != 0).collect()
}
