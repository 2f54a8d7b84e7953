//! Bounded time series for plots: keeps every `stride`-th sample and halves the points
//! (doubling the stride) whenever `capacity` is reached, so memory stays fixed however long
//! the bag is, and the result depends only on the samples (deterministic).

/// A decimated series of (x, y) points.
#[derive(Debug, Clone)]
pub struct Trace {
    capacity: usize,
    stride: u64,
    seen: u64,
    points: Vec<(f64, f64)>,
}

impl Trace {
    pub fn new(capacity: usize) -> Trace {
        Trace {
            capacity: capacity.max(4),
            stride: 1,
            seen: 0,
            points: Vec::new(),
        }
    }

    pub fn push(&mut self, x: f64, y: f64) {
        if self.seen.is_multiple_of(self.stride) {
            self.points.push((x, y));
            if self.points.len() >= self.capacity {
                let mut i = 0;
                self.points.retain(|_| {
                    i += 1;
                    i % 2 == 1
                });
                self.stride *= 2;
            }
        }
        self.seen += 1;
    }

    pub fn points(&self) -> &[(f64, f64)] {
        &self.points
    }

    pub fn into_points(self) -> Vec<(f64, f64)> {
        self.points
    }
}
