//! Exact-position welding, in parallel and deterministically: STL's `f32` corners
//! (the reader) and `f64` vertices (`remove_duplicated_vertices` with tol 0).
//!
//! A corner's key is the bit pattern of its coordinates (-0.0 taken as +0.0, so equal
//! positions get equal keys): [`key`] for `f32`, [`key64`] for `f64`. Ids follow the
//! first appearance of each position, as every STL reader that welds does; the result
//! depends neither on the thread count nor on the hash seed.
//!
//! One hash table over every corner misses the cache on nearly every probe, so the
//! work is split twice, each part with a table that stays in L2:
//! 1. chunks of consecutive corners are welded on their own (files put neighbouring
//!    triangles near each other, so this merges most repeats), and each chunk's unique
//!    keys are bucketed by the top bits of their hash;
//! 2. each hash group welds its buckets, chunk by chunk, so a key's first entry in a
//!    group is its first appearance in the file;
//! 3. each chunk numbers the keys that first appear in it (a chunk's numbers follow
//!    the previous chunk's), which fixes the vertex order, and maps its corners.
//!
//! Every pass is a parallel loop over chunks or groups whose outputs are disjoint, so
//! no result depends on scheduling.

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
        // One folded multiply per 16 bytes (as foldhash does): an `f32` key takes one.
        let [a, b, c] = k.words();
        let h = fold_mul(a ^ self.0, b ^ 0x9E37_79B9_7F4A_7C15);
        if c == 0 {
            h
        } else {
            fold_mul(h ^ c, 0xD6E8_FEB8_6659_FD93)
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

/// Corners per chunk: a chunk's table (8 bytes a slot) and keys stay in L2.
#[cfg(not(fuzzing))]
const LOCAL: usize = 3 << 13;
#[cfg(fuzzing)]
const LOCAL: usize = 6;

/// Unique keys per hash group, on average, that keeps a group's table in L2.
#[cfg(not(fuzzing))]
const GROUP_TARGET: usize = 1 << 14;
#[cfg(fuzzing)]
const GROUP_TARGET: usize = 1;

/// Welds the corners of [`Corners`]: `(the distinct keys in id order, one id per
/// corner)`; ids number the distinct positions by their first corner.
pub fn weld<K: WeldKey>(corners: &(impl Corners<K> + ?Sized)) -> (Vec<K>, Vec<u32>) {
    weld_with(corners, |k| k, LOCAL, GROUP_TARGET)
}

/// [`weld`], with each distinct key turned into a vertex by `vertex` as it is
/// numbered (no array of keys in between): `(vertices in id order, one id per
/// corner)`.
pub fn weld_map<K: WeldKey, V: Copy + Default + Send + Sync>(
    corners: &(impl Corners<K> + ?Sized),
    vertex: impl Fn(K) -> V + Sync,
) -> (Vec<V>, Vec<u32>) {
    weld_with(corners, vertex, LOCAL, GROUP_TARGET)
}

/// A chunk's unique keys, welded locally, bucketed by hash group (so the group pass
/// reads its input sequentially).
struct Chunk<K> {
    /// The unique keys by group, in local id order within a group.
    keys: Vec<K>,
    /// The local id of each of `keys`.
    order: Vec<u32>,
    /// Bucket `g` is `keys[bounds[g]..bounds[g + 1]]`.
    bounds: Vec<u32>,
}

/// A hash group's weld of its buckets, taken chunk by chunk.
struct Group {
    /// The group id of each of its entries, in the order they were taken.
    ids: Vec<u32>,
    /// `(chunk, position in the chunk's keys)` of the first entry of each group id.
    firsts: Vec<(u32, u32)>,
    /// `firsts[first_of[k]..first_of[k + 1]]` lie in chunk `k`.
    first_of: Vec<u32>,
    /// Chunk `k`'s bucket starts at `ids[entry_of[k]]`.
    entry_of: Vec<u32>,
}

fn weld_with<K: WeldKey, V: Copy + Default + Send + Sync>(
    corners: &(impl Corners<K> + ?Sized),
    vertex: impl Fn(K) -> V + Sync,
    local: usize,
    group_target: usize,
) -> (Vec<V>, Vec<u32>) {
    let n = corners.len();
    let hasher = Hasher::new();
    // Group count from an estimate of the unique keys (a third of the corners).
    let bits = (n / 3 / group_target)
        .next_power_of_two()
        .trailing_zeros()
        .min(8);
    let ngroups = 1usize << bits;
    let group_of = move |h: u64| -> usize {
        if bits == 0 {
            0
        } else {
            (h >> (64 - bits)) as usize
        }
    };

    // 1. Local weld per chunk; `faces` holds local ids until step 3.
    let mut faces = vec![0u32; n];
    let chunks: Vec<Chunk<K>> = faces
        .par_chunks_mut(local)
        .enumerate()
        .map_init(
            || (Slots::default(), Vec::new(), Vec::new()),
            |(slots, keys, groups), (k, out)| {
                let mut t = Table::new(slots, keys, out.len());
                groups.clear();
                // Blocks of corners are hashed and their slots loaded first, so the
                // cache misses of a block overlap instead of queueing behind each
                // probe's branches.
                const BLOCK: usize = 32;
                let mut block = [(K::default(), 0u64); BLOCK];
                for (b, outs) in out.chunks_mut(BLOCK).enumerate() {
                    let first = k * local + b * BLOCK;
                    for (j, e) in block[..outs.len()].iter_mut().enumerate() {
                        let key = corners.key(first + j);
                        let h = hasher.hash(&key);
                        t.touch(h);
                        *e = (key, h);
                    }
                    for (o, &(key, h)) in outs.iter_mut().zip(&block) {
                        let (id, new) = t.id(key, h);
                        if new {
                            groups.push(group_of(h) as u8);
                        }
                        *o = id;
                    }
                }
                bucket(t.keys, groups, ngroups)
            },
        )
        .collect();
    let nchunks = chunks.len();

    // 2. Per group, its buckets in chunk order.
    let groups: Vec<Group> = (0..ngroups)
        .into_par_iter()
        .map_init(
            || (Slots::default(), Vec::new()),
            |(slots, keys), g| {
                let size: usize = chunks
                    .iter()
                    .map(|c| (c.bounds[g + 1] - c.bounds[g]) as usize)
                    .sum();
                let mut t = Table::new(slots, keys, size);
                let mut grp = Group {
                    ids: Vec::with_capacity(size),
                    firsts: Vec::new(),
                    first_of: Vec::with_capacity(nchunks + 1),
                    entry_of: Vec::with_capacity(nchunks + 1),
                };
                for (k, c) in chunks.iter().enumerate() {
                    grp.first_of.push(grp.firsts.len() as u32);
                    grp.entry_of.push(grp.ids.len() as u32);
                    let (a, b) = (c.bounds[g], c.bounds[g + 1]);
                    for (&key, p) in c.keys[a as usize..b as usize].iter().zip(a..) {
                        let (id, new) = t.id(key, hasher.hash(&key));
                        if new {
                            grp.firsts.push((k as u32, p));
                        }
                        grp.ids.push(id);
                    }
                }
                grp.first_of.push(grp.firsts.len() as u32);
                grp.entry_of.push(grp.ids.len() as u32);
                grp
            },
        )
        .collect();

    // 3a. Each chunk numbers the keys first seen in it, in local id order, after the
    // previous chunks' keys: `rank[p]` is the vertex id of the first-seen key `p`.
    let counts: Vec<usize> = (0..nchunks)
        .map(|k| {
            groups
                .iter()
                .map(|g| (g.first_of[k + 1] - g.first_of[k]) as usize)
                .sum()
        })
        .collect();
    let total: usize = counts.iter().sum();
    let mut vertices = vec![V::default(); total];
    let mut base = 0u32;
    let bases: Vec<u32> = counts
        .iter()
        .map(|&c| {
            let b = base;
            base += c as u32;
            b
        })
        .collect();
    let ranks: Vec<Vec<u32>> = split_lengths(&mut vertices, counts.iter().copied())
        .into_par_iter()
        .zip(&chunks)
        .enumerate()
        .map_init(Vec::new, |first, (k, (verts, c))| {
            // first[l] = 1 + the position of local id l when it is first seen here.
            first.clear();
            first.resize(c.keys.len(), 0u32);
            for g in &groups {
                let fs = &g.firsts[g.first_of[k] as usize..g.first_of[k + 1] as usize];
                for &(_, p) in fs {
                    first[c.order[p as usize] as usize] = p + 1;
                }
            }
            let mut rank = vec![u32::MAX; c.keys.len()];
            let mut r = 0usize;
            for &f in first.iter() {
                if f > 0 {
                    let p = (f - 1) as usize;
                    verts[r] = vertex(c.keys[p]);
                    rank[p] = bases[k] + r as u32;
                    r += 1;
                }
            }
            rank
        })
        .collect();

    // 3b. Each group's ids as vertex ids.
    let vertex_of: Vec<Vec<u32>> = groups
        .par_iter()
        .map(|g| {
            g.firsts
                .iter()
                .map(|&(k, p)| ranks[k as usize][p as usize])
                .collect()
        })
        .collect();
    drop(ranks);

    // 3c. Each chunk's local ids as vertex ids, then its corners.
    faces
        .par_chunks_mut(local)
        .zip(&chunks)
        .enumerate()
        .for_each_init(Vec::new, |ids, (k, (out, c))| {
            ids.clear();
            ids.resize(c.keys.len(), 0u32);
            for (g, (grp, vof)) in groups.iter().zip(&vertex_of).enumerate() {
                let ls = &c.order[c.bounds[g] as usize..c.bounds[g + 1] as usize];
                let gid = &grp.ids[grp.entry_of[k] as usize..grp.entry_of[k + 1] as usize];
                for (&l, &j) in ls.iter().zip(gid) {
                    ids[l as usize] = vof[j as usize];
                }
            }
            for o in out {
                *o = ids[*o as usize];
            }
        });
    (vertices, faces)
}

/// A chunk's unique keys bucketed by group (a counting sort, stable).
fn bucket<K: WeldKey>(keys: &[K], groups: &[u8], ngroups: usize) -> Chunk<K> {
    let mut bounds = vec![0u32; ngroups + 1];
    for &g in groups {
        bounds[g as usize + 1] += 1;
    }
    for g in 0..ngroups {
        bounds[g + 1] += bounds[g];
    }
    let mut fill = bounds.clone();
    let mut sorted = vec![K::default(); keys.len()];
    let mut order = vec![0u32; keys.len()];
    for (l, (&k, &g)) in keys.iter().zip(groups).enumerate() {
        let at = &mut fill[g as usize];
        sorted[*at as usize] = k;
        order[*at as usize] = l as u32;
        *at += 1;
    }
    Chunk {
        keys: sorted,
        order,
        bounds,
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

/// The slots of a [`Table`], reused from table to table: a slot is in use only when
/// it carries the current generation, so a new table costs no clearing.
#[derive(Default)]
struct Slots {
    v: Vec<u64>,
    generation: u64,
}

/// An open-addressing table of keys with ids in insertion order, sized for `expect`
/// distinct keys at most (then at most 3/4 full), so it never grows. A slot holds its
/// table's generation (16 bits), 16 bits of the key's hash and `id` (32 bits), with
/// the keys beside in id order: a probe reads 8 bytes and compares a key only when
/// the hash bits agree.
struct Table<'a, K> {
    slots: &'a mut [u64],
    /// Generation and hash bits a slot of this table starts with.
    generation: u64,
    keys: &'a mut Vec<K>,
}

impl<'a, K: WeldKey> Table<'a, K> {
    /// A table for at most `expect` distinct keys, on reused `slots` and `keys`.
    fn new(slots: &'a mut Slots, keys: &'a mut Vec<K>, expect: usize) -> Self {
        let size = (expect + expect / 3).next_power_of_two().max(64);
        if slots.v.len() < size || slots.generation == 0xFFFF {
            slots.v.clear();
            slots.v.resize(size, 0);
            slots.generation = 0;
        }
        slots.generation += 1;
        keys.clear();
        Table {
            slots: &mut slots.v,
            generation: slots.generation,
            keys,
        }
    }

    /// Loads the first slot of hash `h` (into the cache: the value is unused).
    #[inline(always)]
    fn touch(&self, h: u64) {
        std::hint::black_box(self.slots[h as usize & (self.slots.len() - 1)]);
    }

    /// The id of `k` (whose hash is `h`) and whether it is new.
    #[inline(always)]
    fn id(&mut self, k: K, h: u64) -> (u32, bool) {
        let mask = self.slots.len() - 1;
        // Hash bits 32..48: the top bits pick the group, the low ones the slot.
        let head = self.generation << 16 | (h >> 32 & 0xFFFF);
        let mut i = h as usize & mask;
        loop {
            let s = self.slots[i];
            if s >> 48 != self.generation {
                let id = self.keys.len() as u32;
                self.slots[i] = head << 32 | u64::from(id);
                self.keys.push(k);
                return (id, true);
            }
            if s >> 32 == head {
                let id = s as u32;
                if self.keys[id as usize] == k {
                    return (id, false);
                }
            }
            i = (i + 1) & mask;
        }
    }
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
    fn reused_slots_start_empty_across_generations() {
        // More tables than generations, on one `Slots`: each must start empty.
        let mut slots = Slots::default();
        let mut keys = Vec::new();
        let hasher = Hasher::new();
        for t in 0..70_000u32 {
            let mut table = Table::<Key>::new(&mut slots, &mut keys, 3);
            for (i, k) in [[t, 1, 2], [t, 1, 2], [t + 1, 0, 0]]
                .into_iter()
                .enumerate()
            {
                let got = table.id(k, hasher.hash(&k));
                assert_eq!(got, [(0, true), (0, false), (1, true)][i], "table {t}");
            }
        }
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
                assert_eq!(got, want, "n = {n}, threads = {threads}");
                // Small chunks and groups: many of each even for small inputs.
                for (local, target) in [(3, 1), (96, 4), (999, 50)] {
                    if local == 3 && n > 1000 {
                        continue; // a chunk per triangle: too many chunks
                    }
                    let small = pool.install(|| weld_with(&keys[..], |k| k, local, target));
                    assert_eq!(small, want, "n = {n}, local = {local}, target = {target}");
                }
                let got64 = pool.install(|| weld(&keys64[..]));
                assert_eq!(got64, want64, "f64, n = {n}, threads = {threads}");
            }
        }
    }
}
