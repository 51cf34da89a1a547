//! Exact-position welding, in parallel and deterministically: STL's `f32` corners
//! (the reader) and `f64` vertices (`remove_duplicated_vertices` with tol 0).
//!
//! A corner's key is the bit pattern of its coordinates (-0.0 taken as +0.0, so equal
//! positions get equal keys): [`key`] for `f32`, [`key64`] for `f64`. Ids follow the
//! first appearance of each position, as every STL reader that welds does; the result
//! depends neither on the thread count nor on the hash seed.
//!
//! One hash table over every corner misses the cache on nearly every probe, so the
//! corners are split by the top bits of their hash into groups of a few ten thousand
//! (a counting sort whose input and output are both in corner order), each group is
//! welded with a small open-addressing table of its own (in parallel), and the unique
//! positions are then numbered by their first corner through a prefix sum of "first
//! corner" flags. Every pass is a parallel loop over fixed chunks or groups whose
//! outputs are disjoint slices, so no pass depends on scheduling.

use rayon::prelude::*;

/// A position's key: the bits of its coordinates, hashed through three words.
pub trait WeldKey: Copy + Eq + Default + Send + Sync {
    /// The key as three 64-bit words (for hashing).
    fn words(&self) -> [u64; 3];
}

/// The key of an `f32` position: the bits of its `x`, `y`, `z`.
pub type Key = [u32; 3];

/// The key of an `f64` position.
pub type Key64 = [u64; 3];

impl WeldKey for Key {
    #[inline]
    fn words(&self) -> [u64; 3] {
        [
            u64::from(self[0]) | (u64::from(self[1]) << 32),
            u64::from(self[2]),
            0,
        ]
    }
}

impl WeldKey for Key64 {
    #[inline]
    fn words(&self) -> [u64; 3] {
        *self
    }
}

/// The key of an `f32` position (-0.0 + 0.0 == +0.0).
#[inline]
pub fn key(p: [f32; 3]) -> Key {
    p.map(|c| (c + 0.0).to_bits())
}

/// The key of an `f64` position (-0.0 + 0.0 == +0.0).
#[inline]
pub fn key64(p: [f64; 3]) -> Key64 {
    p.map(|c| (c + 0.0).to_bits())
}

/// Corners per chunk of the parallel passes.
const CHUNK: usize = 1 << 16;

/// Corners per group, on average, that keeps a group's table in the L2 cache.
const GROUP_TARGET: usize = 1 << 15;

#[inline]
fn fold_mul(a: u64, b: u64) -> u64 {
    let m = u128::from(a) * u128::from(b);
    (m as u64) ^ ((m >> 64) as u64)
}

/// A seeded multiply-fold hash of a key. The seed comes from std's random state, so
/// inputs that collide cannot be prepared in advance (a fixed hash would let a
/// crafted file make every probe chain long).
#[derive(Clone, Copy)]
struct Hasher(u64);

impl Hasher {
    fn new() -> Self {
        use std::hash::BuildHasher;
        Hasher(std::collections::hash_map::RandomState::new().hash_one(0x5eed_u64))
    }

    #[inline]
    fn hash<K: WeldKey>(self, k: &K) -> u64 {
        let [a, b, c] = k.words();
        let h = fold_mul(a ^ self.0, 0x9E37_79B9_7F4A_7C15 ^ b);
        let h = fold_mul(h ^ b, 0xD6E8_FEB8_6659_FD93 ^ c);
        if c == 0 {
            h
        } else {
            fold_mul(h ^ c, 0x9E37_79B9_7F4A_7C15)
        }
    }
}

/// The corners to weld: their number and the key of each (any order of access).
pub trait Corners<K: WeldKey>: Sync {
    /// Number of corners.
    fn len(&self) -> usize;
    /// Whether there are none.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// Key of corner `c`.
    fn key(&self, c: usize) -> K;
}

impl<K: WeldKey> Corners<K> for [K] {
    fn len(&self) -> usize {
        <[K]>::len(self)
    }
    fn key(&self, c: usize) -> K {
        self[c]
    }
}

/// Splits `v` into consecutive mutable slices of the given lengths.
fn split_lengths<T>(mut v: &mut [T], lens: impl Iterator<Item = usize>) -> Vec<&mut [T]> {
    let mut out = Vec::new();
    for n in lens {
        let (a, b) = v.split_at_mut(n);
        out.push(a);
        v = b;
    }
    out
}

/// Welds the corners of [`Corners`]: `(the distinct keys in id order, one id per
/// corner)`; ids number the distinct positions by their first corner.
///
/// Files put neighbouring triangles near each other, so chunks of consecutive corners
/// are welded first, each with a table that stays in the cache; the keys unique
/// within each chunk, concatenated in chunk order, keep the first-appearance order,
/// and only they go through the grouped weld, usually a third of the corners.
pub fn weld<K: WeldKey>(corners: &(impl Corners<K> + ?Sized)) -> (Vec<K>, Vec<u32>) {
    let n = corners.len();
    let hasher = Hasher::new();
    let mut faces = vec![0u32; n];
    let locals: Vec<Vec<K>> = faces
        .par_chunks_mut(LOCAL)
        .enumerate()
        .map_init(Vec::new, |table, (k, out)| {
            let mut t = Table::new(table, out.len() / 3);
            for (j, o) in out.iter_mut().enumerate() {
                *o = t.id(corners.key(k * LOCAL + j), hasher).0;
            }
            t.keys
        })
        .collect();
    let mut offsets = Vec::with_capacity(locals.len());
    let mut total = 0usize;
    for l in &locals {
        offsets.push(total);
        total += l.len();
    }
    let uniq: Vec<K> = locals.concat();
    drop(locals);
    let (vertices, ids) = weld_grouped(&uniq[..], hasher);
    drop(uniq);
    faces
        .par_chunks_mut(LOCAL)
        .zip(offsets)
        .for_each(|(out, off)| {
            for o in out {
                *o = ids[off + *o as usize];
            }
        });
    (vertices, faces)
}

/// Corners per chunk of the local weld (its table and keys fit in L2).
const LOCAL: usize = 3 << 14;

/// An open-addressing table of keys, ids in insertion order, grown when half full.
/// A slot holds its key beside its id, so a probe costs one cache miss, not two.
struct Table<'a, K> {
    slots: &'a mut Vec<(K, u32)>,
    keys: Vec<K>,
}

impl<'a, K: WeldKey> Table<'a, K> {
    /// A table expecting about `expect` distinct keys, on reused `slots`.
    fn new(slots: &'a mut Vec<(K, u32)>, expect: usize) -> Self {
        let size = (2 * expect).next_power_of_two().max(64);
        slots.clear();
        slots.resize(size, (K::default(), u32::MAX));
        Table {
            slots,
            keys: Vec::with_capacity(expect),
        }
    }

    /// The id of `k` and whether it is new.
    #[inline]
    fn id(&mut self, k: K, hasher: Hasher) -> (u32, bool) {
        let mask = self.slots.len() - 1;
        let mut i = hasher.hash(&k) as usize & mask;
        loop {
            let (sk, t) = self.slots[i];
            if t == u32::MAX {
                let id = self.keys.len() as u32;
                self.slots[i] = (k, id);
                self.keys.push(k);
                if 2 * self.keys.len() > self.slots.len() {
                    self.grow(hasher);
                }
                return (id, true);
            }
            if sk == k {
                return (t, false);
            }
            i = (i + 1) & mask;
        }
    }

    fn grow(&mut self, hasher: Hasher) {
        let size = 2 * self.slots.len();
        self.slots.clear();
        self.slots.resize(size, (K::default(), u32::MAX));
        for (j, k) in self.keys.iter().enumerate() {
            let mut i = hasher.hash(k) as usize & (size - 1);
            while self.slots[i].1 != u32::MAX {
                i = (i + 1) & (size - 1);
            }
            self.slots[i] = (*k, j as u32);
        }
    }
}

/// The grouped weld of [`weld`], on keys that repeat less.
fn weld_grouped<K: WeldKey>(
    corners: &(impl Corners<K> + ?Sized),
    hasher: Hasher,
) -> (Vec<K>, Vec<u32>) {
    let n = corners.len();
    if n == 0 {
        return (Vec::new(), Vec::new());
    }
    let bits = (n / GROUP_TARGET)
        .next_power_of_two()
        .trailing_zeros()
        .min(8);
    let groups = 1usize << bits;
    let group_of = |h: u64| -> usize {
        if bits == 0 {
            0
        } else {
            (h >> (64 - bits)) as usize
        }
    };

    // Pass 1: the group of every corner and, per chunk, how many corners each group has.
    let mut grp = vec![0u8; n];
    let hist: Vec<Vec<u32>> = grp
        .par_chunks_mut(CHUNK)
        .enumerate()
        .map(|(i, g)| {
            let mut h = vec![0u32; groups];
            for (j, g) in g.iter_mut().enumerate() {
                let x = group_of(hasher.hash(&corners.key(i * CHUNK + j)));
                *g = x as u8;
                h[x] += 1;
            }
            h
        })
        .collect();
    let mut sizes = vec![0usize; groups];
    for h in &hist {
        for (s, &c) in sizes.iter_mut().zip(h) {
            *s += c as usize;
        }
    }

    // Pass 2: (key, corner) grouped, in corner order within a group, so the welding
    // below reads its input sequentially. Each task owns a range of groups and so a
    // contiguous part of `entries`.
    let tasks = groups.min(rayon::current_num_threads().max(1));
    let per_task = groups.div_ceil(tasks);
    let range = |t: usize| (t * per_task).min(groups)..((t + 1) * per_task).min(groups);
    let mut entries: Vec<(K, u32)> = vec![(K::default(), 0); n];
    split_lengths(
        &mut entries,
        (0..tasks).map(|t| sizes[range(t)].iter().sum()),
    )
    .into_par_iter()
    .enumerate()
    .for_each(|(t, part)| {
        let r = range(t);
        let mut fill = vec![0usize; r.len()];
        let mut acc = 0;
        for (f, &s) in fill.iter_mut().zip(&sizes[r.clone()]) {
            *f = acc;
            acc += s;
        }
        for (c, &g) in grp.iter().enumerate() {
            let g = g as usize;
            if r.contains(&g) {
                part[fill[g - r.start]] = (corners.key(c), c as u32);
                fill[g - r.start] += 1;
            }
        }
    });

    // Pass 3: per group, a local id for every entry (replacing its corner id), with the
    // first corner and the key of each local id.
    let welded: Vec<(Vec<u32>, Vec<K>)> = split_lengths(&mut entries, sizes.iter().copied())
        .into_par_iter()
        .map_init(Vec::new, |table, part| weld_group(part, table, hasher))
        .collect();

    // Pass 4: global ids, in order of first corners: flags, then a prefix sum per chunk.
    // `faces` first holds each first corner's global id, then every corner's.
    let mut first = vec![false; n];
    for (f, _) in &welded {
        for &c in f {
            first[c as usize] = true;
        }
    }
    let counts: Vec<u32> = first
        .par_chunks(CHUNK)
        .map(|f| f.iter().filter(|&&x| x).count() as u32)
        .collect();
    let mut starts = Vec::with_capacity(counts.len());
    let mut total = 0u32;
    for &c in &counts {
        starts.push(total);
        total += c;
    }
    let mut faces = vec![0u32; n];
    faces
        .par_chunks_mut(CHUNK)
        .zip(first.par_chunks(CHUNK))
        .zip(&starts)
        .for_each(|((out, f), &s)| {
            let mut g = s;
            for (o, &is) in out.iter_mut().zip(f) {
                if is {
                    *o = g;
                    g += 1;
                }
            }
        });
    drop(first);
    let global: Vec<Vec<u32>> = welded
        .par_iter()
        .map(|(f, _)| f.iter().map(|&c| faces[c as usize]).collect())
        .collect();
    let mut vertices = vec![K::default(); total as usize];
    for ((_, keys), ids) in welded.iter().zip(&global) {
        for (k, &id) in keys.iter().zip(ids) {
            vertices[id as usize] = *k;
        }
    }
    drop(welded);

    // Pass 5: every corner's global id, in corner order: per chunk, a cursor per group
    // into the grouped entries.
    let mut cursors = Vec::with_capacity(hist.len());
    let mut cur = Vec::with_capacity(groups);
    let mut acc = 0usize;
    for &s in &sizes {
        cur.push(acc);
        acc += s;
    }
    for h in &hist {
        cursors.push(cur.clone());
        for (c, &x) in cur.iter_mut().zip(h) {
            *c += x as usize;
        }
    }
    faces
        .par_chunks_mut(CHUNK)
        .zip(grp.par_chunks(CHUNK))
        .zip(cursors)
        .for_each(|((out, g), mut cur)| {
            for (o, &g) in out.iter_mut().zip(g) {
                let g = g as usize;
                *o = global[g][entries[cur[g]].1 as usize];
                cur[g] += 1;
            }
        });
    (vertices, faces)
}

/// Welds one group. `part` holds the group's `(key, corner)` entries in corner order;
/// each corner id is replaced by the entry's local id. Returns the first corner and
/// the key of each local id. `slots` is scratch space reused between groups.
fn weld_group<K: WeldKey>(
    part: &mut [(K, u32)],
    slots: &mut Vec<(K, u32)>,
    hasher: Hasher,
) -> (Vec<u32>, Vec<K>) {
    // Most keys reaching here are distinct (repeats were merged per chunk).
    let mut t = Table::new(slots, part.len());
    let mut firsts = Vec::new();
    for e in part.iter_mut() {
        let (id, new) = t.id(e.0, hasher);
        if new {
            firsts.push(e.1);
        }
        e.1 = id;
    }
    (firsts, t.keys)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The plain definition: ids by first appearance through a map.
    fn reference<K: WeldKey + std::hash::Hash>(keys: &[K]) -> (Vec<K>, Vec<u32>) {
        let mut map = std::collections::HashMap::new();
        let mut v = Vec::new();
        let f = keys
            .iter()
            .map(|k| {
                *map.entry(*k).or_insert_with(|| {
                    v.push(*k);
                    (v.len() - 1) as u32
                })
            })
            .collect();
        (v, f)
    }

    #[test]
    fn matches_the_definition_for_any_thread_count() {
        // A grid with every position used six times, shuffled by a fixed LCG, plus
        // -0.0 vs +0.0: sizes below and above one group and one chunk.
        for n in [0usize, 1, 7, 1000, 200_000] {
            let mut state = 12345u64;
            let mut keys = Vec::with_capacity(n);
            for _ in 0..n {
                state = state
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                let i = (state >> 33) % (n as u64 / 6 + 1);
                let x = if i.is_multiple_of(5) {
                    -0.0f32
                } else {
                    i as f32
                };
                keys.push(key([x, (i % 7) as f32, 0.5]));
            }
            let keys64: Vec<Key64> = keys
                .iter()
                .map(|k| key64(k.map(|b| f64::from(f32::from_bits(b)))))
                .collect();
            let want = reference(&keys);
            let want64 = reference(&keys64);
            assert_eq!(want.1, want64.1);
            for threads in [1, 2, 3] {
                let pool = rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build()
                    .unwrap();
                let got = pool.install(|| weld(&keys[..]));
                let grouped = pool.install(|| weld_grouped(&keys[..], Hasher::new()));
                assert_eq!(grouped, want, "grouped, n = {n}, threads = {threads}");
                assert_eq!(got, want, "n = {n}, threads = {threads}");
                let got64 = pool.install(|| weld(&keys64[..]));
                assert_eq!(got64, want64, "f64, n = {n}, threads = {threads}");
            }
        }
    }
}
