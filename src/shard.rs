//! Work split over machines: `--shard K/N` takes the K-th of N deterministic slices of a
//! list (table runs, bags of a folder). K counts from 1. Slicing rule: item `i` (0-based, in
//! the list's fixed order) belongs to shard `i mod N + 1` — round robin, so neighbouring
//! items, which tend to cost alike (one soil's slopes, one archive's day), spread over all
//! shards and every shard gets ⌊len/N⌋ or ⌈len/N⌉ items.

use std::fmt;
use std::str::FromStr;

/// Most shards of one job.
pub const MAX_SHARDS: usize = 1_000_000;

/// Shard K of N (1 ≤ K ≤ N).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub struct Shard {
    /// K, from 1.
    pub index: usize,
    /// N.
    pub count: usize,
}

/// Why a `K/N` text is not a shard.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("shard '{text}': {reason} (give K/N with 1 ≤ K ≤ N, e.g. 1/3, 2/3, 3/3)")]
pub struct ShardError {
    pub text: String,
    pub reason: String,
}

impl Shard {
    /// The whole list as one shard.
    pub const WHOLE: Shard = Shard { index: 1, count: 1 };

    /// Shard `index` of `count`, checked.
    pub fn new(index: usize, count: usize) -> Result<Shard, ShardError> {
        let err = |reason: String| ShardError {
            text: format!("{index}/{count}"),
            reason,
        };
        if count == 0 {
            return Err(err("N must be at least 1".into()));
        }
        if count > MAX_SHARDS {
            return Err(err(format!("N must be at most {MAX_SHARDS}")));
        }
        if index == 0 {
            return Err(err("K counts from 1".into()));
        }
        if index > count {
            return Err(err(format!("K = {index} is greater than N = {count}")));
        }
        Ok(Shard { index, count })
    }

    /// Whether item `i` (0-based) of the list belongs to this shard.
    pub fn contains(&self, i: usize) -> bool {
        self.count > 0 && i % self.count == self.index.wrapping_sub(1)
    }

    /// The indices of this shard's items in a list of `len`, ascending.
    pub fn indices(&self, len: usize) -> impl Iterator<Item = usize> {
        // An unchecked shard (fields set by hand, K or N 0) yields nothing rather than panic.
        let start = if self.index == 0 || self.count == 0 {
            len
        } else {
            self.index - 1
        };
        (start..len).step_by(self.count.max(1))
    }

    /// This shard's items of `items`, in order.
    pub fn select<T: Clone>(&self, items: &[T]) -> Vec<T> {
        self.indices(items.len())
            .filter_map(|i| items.get(i).cloned())
            .collect()
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl FromStr for Shard {
    type Err = ShardError;

    fn from_str(s: &str) -> Result<Shard, ShardError> {
        let err = |reason: &str| ShardError {
            text: s.to_string(),
            reason: reason.into(),
        };
        let (k, n) = s
            .split_once('/')
            .ok_or_else(|| err("no '/' between K and N"))?;
        let number = |part: &str, what: &str| -> Result<usize, ShardError> {
            let part = part.trim();
            if part.is_empty() || !part.bytes().all(|b| b.is_ascii_digit()) {
                return Err(err(&format!("{what} '{part}' is not a whole number")));
            }
            part.parse()
                .map_err(|_| err(&format!("{what} '{part}' is too large")))
        };
        let (k, n) = (number(k, "K")?, number(n, "N")?);
        Shard::new(k, n).map_err(|e| ShardError {
            text: s.to_string(),
            reason: e.reason,
        })
    }
}

/// The bags of `shard` of a folder's sorted bags (`bags`: `None` when `path` is one bag, not
/// a folder); no shard: all of them. A shard of one bag is an error naming it.
pub fn folder_shard(
    shard: Option<Shard>,
    path: &std::path::Path,
    bags: Option<Vec<std::path::PathBuf>>,
) -> crate::Result<Option<Vec<std::path::PathBuf>>> {
    match (shard, bags) {
        (None, bags) => Ok(bags),
        (Some(s), Some(bags)) => Ok(Some(s.select(&bags))),
        (Some(s), None) => Err(crate::Error::NoSolution(format!(
            "--shard {s}: {} is one bag, not a folder of bags (shards split a folder's bags)",
            path.display()
        ))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_refuses_with_the_reason() {
        assert_eq!("2/3".parse(), Ok(Shard { index: 2, count: 3 }));
        assert_eq!("3/3".parse(), Ok(Shard { index: 3, count: 3 }));
        for (text, reason) in [
            ("0/3", "K counts from 1"),
            ("4/3", "K = 4 is greater than N = 3"),
            ("1/0", "N must be at least 1"),
            ("a/b", "K 'a' is not a whole number"),
            ("1/b", "N 'b' is not a whole number"),
            ("-1/3", "K '-1' is not a whole number"),
            ("3", "no '/'"),
            ("/3", "K '' is not a whole number"),
            ("99999999999999999999999/3", "too large"),
        ] {
            let e = text.parse::<Shard>().unwrap_err();
            assert!(e.to_string().contains(reason), "{text}: {e}");
            assert!(e.to_string().contains(&format!("'{text}'")), "{text}: {e}");
        }
    }

    #[test]
    fn shards_partition_the_list_evenly() {
        for len in [0usize, 1, 5, 41, 100] {
            for n in 1..=7 {
                let mut seen = vec![0u32; len];
                for k in 1..=n {
                    let s = Shard::new(k, n).unwrap();
                    let idx: Vec<usize> = s.indices(len).collect();
                    assert!(idx.iter().all(|i| s.contains(*i)));
                    assert!(idx.len() == len / n || idx.len() == len.div_ceil(n));
                    for i in idx {
                        seen[i] += 1;
                    }
                }
                assert!(seen.iter().all(|c| *c == 1), "len {len}, n {n}");
            }
        }
        for bad in [Shard { index: 0, count: 3 }, Shard { index: 1, count: 0 }] {
            assert_eq!(bad.indices(10).count(), 0);
            assert!(!bad.contains(0));
        }
    }
}
