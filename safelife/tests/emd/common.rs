//! Independent reference solvers for the tests: a general min-cost flow (Bellman-Ford
//! shortest paths, no potentials, no supplier/consumer swap) and brute-force enumeration.

/// A tiny general min-cost-flow network.
pub struct Network {
    /// (to, capacity, cost, reverse edge index)
    adj: Vec<Vec<(usize, i64, i64, usize)>>,
}

impl Network {
    pub fn new(nodes: usize) -> Self {
        Self {
            adj: vec![Vec::new(); nodes],
        }
    }

    pub fn add_edge(&mut self, from: usize, to: usize, cap: i64, cost: i64) {
        let rf = self.adj[to].len();
        let rt = self.adj[from].len();
        self.adj[from].push((to, cap, cost, rf));
        self.adj[to].push((from, 0, -cost, rt));
    }

    /// Sends up to `want` units s -> t at minimum cost; returns (sent, cost).
    pub fn min_cost_flow(&mut self, s: usize, t: usize, want: i64) -> (i64, i64) {
        let n = self.adj.len();
        let (mut sent, mut total) = (0i64, 0i64);
        while sent < want {
            // Bellman-Ford (handles the negative reverse edges directly).
            let mut dist = vec![i64::MAX; n];
            let mut prev: Vec<Option<(usize, usize)>> = vec![None; n];
            dist[s] = 0;
            for _ in 0..n {
                let mut changed = false;
                for u in 0..n {
                    if dist[u] == i64::MAX {
                        continue;
                    }
                    for (ei, &(v, cap, cost, _)) in self.adj[u].iter().enumerate() {
                        if cap > 0 && dist[u] + cost < dist[v] {
                            dist[v] = dist[u] + cost;
                            prev[v] = Some((u, ei));
                            changed = true;
                        }
                    }
                }
                if !changed {
                    break;
                }
            }
            if dist[t] == i64::MAX {
                break;
            }
            let mut push = want - sent;
            let mut v = t;
            while let Some((u, ei)) = prev[v] {
                push = push.min(self.adj[u][ei].1);
                v = u;
            }
            let mut v = t;
            while let Some((u, ei)) = prev[v] {
                self.adj[u][ei].1 -= push;
                let r = self.adj[u][ei].3;
                self.adj[v][r].1 += push;
                v = u;
            }
            sent += push;
            total += push * dist[t];
        }
        (sent, total)
    }
}

/// Reference for `min_cost_partial_transport`: supplier i -> consumer j at cost[i*k+j], all
/// demand met.
pub fn reference_transport(supply: &[i64], demand: &[i64], cost: &[i64]) -> i64 {
    let (m, k) = (supply.len(), demand.len());
    let (s, t) = (m + k, m + k + 1);
    let mut net = Network::new(m + k + 2);
    for (i, &x) in supply.iter().enumerate() {
        net.add_edge(s, i, x, 0);
    }
    for (j, &x) in demand.iter().enumerate() {
        net.add_edge(m + j, t, x, 0);
    }
    for i in 0..m {
        for j in 0..k {
            net.add_edge(i, m + j, i64::MAX / 4, cost[i * k + j]);
        }
    }
    let want: i64 = demand.iter().sum();
    let (sent, c) = net.min_cost_flow(s, t, want);
    assert_eq!(sent, want, "reference: infeasible");
    c
}

/// Exhaustive search over all integer flows (tiny problems only).
pub fn brute_force_transport(supply: &[i64], demand: &[i64], cost: &[i64]) -> i64 {
    struct Search<'a> {
        k: usize,
        cost: &'a [i64],
        sup: Vec<i64>,
        dem: Vec<i64>,
        best: i64,
    }
    impl Search<'_> {
        fn rec(&mut self, cell: usize, acc: i64) {
            if cell == self.cost.len() {
                if self.dem.iter().all(|&d| d == 0) && acc < self.best {
                    self.best = acc;
                }
                return;
            }
            let (i, j) = (cell / self.k, cell % self.k);
            let max = self.sup[i].min(self.dem[j]);
            for f in 0..=max {
                self.sup[i] -= f;
                self.dem[j] -= f;
                self.rec(cell + 1, acc + f * self.cost[cell]);
                self.sup[i] += f;
                self.dem[j] += f;
            }
        }
    }
    let mut search = Search {
        k: demand.len(),
        cost,
        sup: supply.to_vec(),
        dem: demand.to_vec(),
        best: i64::MAX,
    };
    search.rec(0, 0);
    search.best
}

/// Reference `emd_hat_gd_metric<double>`: the same floating-point pipeline written out
/// directly, with the integer problem solved as a min-cost flow from a-bins to b-bins whose
/// value is min(sum iP, sum iQ) (no swap, costs always C[a][b]).
pub fn reference_emd_hat(a: &[f64], b: &[f64], cost: &[f64], penalty: f64) -> f64 {
    let n = a.len();
    let mut sum_p = 0.0;
    let mut sum_q = 0.0;
    let mut max_c = cost[0];
    for i in 0..n {
        sum_p += a[i];
        sum_q += b[i];
        for j in 0..n {
            if cost[i * n + j] > max_c {
                max_c = cost[i * n + j];
            }
        }
    }
    let min_sum = f64::min(sum_p, sum_q);
    let max_sum = f64::max(sum_p, sum_q);
    let pq = 1e6 / max_sum;
    let cn = 1e6 / max_c;
    let q = |x: f64, f: f64| (x * f + 0.5).floor() as i64;
    let mut ip = vec![0i64; n];
    let mut iq = vec![0i64; n];
    for i in 0..n {
        if a[i] < b[i] {
            iq[i] = q(b[i] - a[i], pq);
        } else {
            ip[i] = q(a[i] - b[i], pq);
        }
    }
    let (s, t) = (2 * n, 2 * n + 1);
    let mut net = Network::new(2 * n + 2);
    for i in 0..n {
        net.add_edge(s, i, ip[i], 0);
        net.add_edge(n + i, t, iq[i], 0);
        for j in 0..n {
            net.add_edge(i, n + j, i64::MAX / 4, q(cost[i * n + j], cn));
        }
    }
    let want = ip.iter().sum::<i64>().min(iq.iter().sum::<i64>());
    let (sent, opt) = net.min_cost_flow(s, t, want);
    assert_eq!(sent, want);
    let mut dist = opt as f64;
    dist /= pq;
    dist /= cn;
    let penalty = if penalty == -1.0 { max_c } else { penalty };
    dist + (max_sum - min_sum) * penalty
}
