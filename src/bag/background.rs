//! A [`BagWriter`] on a thread of its own: the caller encodes each message, the thread
//! writes the records and compresses the chunks, so a replay's simulation and its output
//! bag's zstd run on two cores. A [`Job`] can also run there: messages the thread makes and
//! writes itself from an item the caller sends (the replay's pictures of each plant state).
//! Everything reaches the thread through one FIFO channel in the order given, so the file
//! is, byte for byte, the one the same calls on a [`BagWriter`] write. Memory is bounded: at
//! most [`IN_FLIGHT`] batches wait for the thread (the caller then waits), and their buffers
//! come back for reuse.

use std::path::{Path, PathBuf};
use std::sync::mpsc::{self, Receiver, SyncSender};
use std::thread::JoinHandle;

use super::bag_error;
use super::writer::{encode_error, BagWriter, TopicId};
use crate::error::{Error, Result};
use crate::msgs::{encode_payload_append, RosMessage};

/// Payload bytes, and records, a batch collects before it is handed to the thread.
const BATCH_BYTES: usize = 256 * 1024;
const BATCH_RECORDS: usize = 2048;
/// Batches handed over and not yet written before the caller waits.
const IN_FLIGHT: usize = 4;

/// Work the writer's thread does for the caller: from each item sent with
/// [`BackgroundWriter::send_item`], messages it makes and writes itself.
pub trait Job: Send + 'static {
    type Item: Send + 'static;
    fn run(&mut self, item: Self::Item, writer: &mut BagWriter) -> Result<()>;
}

/// No job: the thread only writes what it is given.
impl Job for () {
    type Item = std::convert::Infallible;
    fn run(&mut self, item: Self::Item, _: &mut BagWriter) -> Result<()> {
        match item {}
    }
}

/// Messages on their way to the writer: payloads back to back, each record its slice's end.
#[derive(Debug)]
struct Batch<I> {
    entries: Vec<Entry<I>>,
    bytes: Vec<u8>,
}

impl<I> Default for Batch<I> {
    fn default() -> Self {
        Batch {
            entries: Vec::new(),
            bytes: Vec::new(),
        }
    }
}

#[derive(Debug)]
enum Entry<I> {
    Record {
        topic: TopicId,
        log_time_ns: u64,
        publish_time_ns: u64,
        end: usize,
    },
    Item(I),
}

enum ToWriter<I> {
    Batch(Batch<I>),
    /// Complete the bag (without it, a closed channel abandons the bag: its temp file goes).
    Finish,
}

/// A bag being written on its own thread (topics are registered on the [`BagWriter`]
/// before [`BackgroundWriter::start`]), with an optional [`Job`] there.
#[derive(Debug)]
pub struct BackgroundWriter<J: Job = ()> {
    path: PathBuf,
    batch: Batch<J::Item>,
    to_writer: Option<SyncSender<ToWriter<J::Item>>>,
    spent: Receiver<Batch<J::Item>>,
    thread: Option<JoinHandle<Result<Option<PathBuf>>>>,
}

impl BackgroundWriter<()> {
    /// Moves `writer` onto a new thread.
    pub fn start(writer: BagWriter) -> Result<BackgroundWriter<()>> {
        BackgroundWriter::start_with(writer, ())
    }
}

impl<J: Job> BackgroundWriter<J> {
    /// Moves `writer` onto a new thread, `job` with it.
    pub fn start_with(writer: BagWriter, job: J) -> Result<BackgroundWriter<J>> {
        let path = writer.path().to_path_buf();
        let (to_writer, inbox) = mpsc::sync_channel::<ToWriter<J::Item>>(IN_FLIGHT);
        let (give_back, spent) = mpsc::channel::<Batch<J::Item>>();
        let thread = std::thread::Builder::new()
            .name("bag-writer".into())
            .spawn(move || write_batches(writer, job, inbox, give_back))
            .map_err(|e| Error::io(&path, e))?;
        Ok(BackgroundWriter {
            path,
            batch: Batch::default(),
            to_writer: Some(to_writer),
            spent,
            thread: Some(thread),
        })
    }

    /// The bag's final path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// As [`BagWriter::write_raw_published`]; the payload is copied.
    pub fn write_raw_published(
        &mut self,
        topic: TopicId,
        log_time_ns: u64,
        publish_time_ns: u64,
        data: &[u8],
    ) -> Result<()> {
        self.batch.bytes.extend_from_slice(data);
        let end = self.batch.bytes.len();
        self.push(Entry::Record {
            topic,
            log_time_ns,
            publish_time_ns,
            end,
        })
    }

    /// Hands `item` to the job, in order with the messages written before and after it.
    pub fn send_item(&mut self, item: J::Item) -> Result<()> {
        self.push(Entry::Item(item))
    }

    fn push(&mut self, e: Entry<J::Item>) -> Result<()> {
        self.batch.entries.push(e);
        if self.batch.bytes.len() >= BATCH_BYTES || self.batch.entries.len() >= BATCH_RECORDS {
            self.hand_over()?;
        }
        Ok(())
    }

    /// As [`BagWriter::write`]: encodes `msg` as CDR here, into the batch, and writes it on
    /// the thread.
    pub fn write<T: RosMessage>(
        &mut self,
        topic: TopicId,
        log_time_ns: u64,
        msg: &T,
    ) -> Result<()> {
        encode_payload_append(msg, &mut self.batch.bytes)
            .map_err(|e| encode_error::<T>(&self.path, e))?;
        let end = self.batch.bytes.len();
        self.push(Entry::Record {
            topic,
            log_time_ns,
            publish_time_ns: log_time_ns,
            end,
        })
    }

    /// Writes what is left, completes the bag as [`BagWriter::finish`] and returns its path.
    pub fn finish(mut self) -> Result<PathBuf> {
        if !self.batch.entries.is_empty() {
            self.hand_over()?;
        }
        self.send(ToWriter::Finish)?;
        self.to_writer = None;
        match self.join()? {
            Some(path) => Ok(path),
            None => Err(bag_error(
                &self.path,
                "the bag writer stopped before the bag was complete",
            )),
        }
    }

    fn hand_over(&mut self) -> Result<()> {
        let next = self.spent.try_recv().unwrap_or_default();
        let full = std::mem::replace(&mut self.batch, next);
        self.send(ToWriter::Batch(full))
    }

    /// Sends to the thread; when it has stopped, its error.
    fn send(&mut self, m: ToWriter<J::Item>) -> Result<()> {
        let sent = match &self.to_writer {
            Some(tx) => tx.send(m).is_ok(),
            None => false,
        };
        if sent {
            return Ok(());
        }
        self.to_writer = None;
        self.join()?;
        Err(bag_error(&self.path, "the bag writer stopped"))
    }

    /// Waits for the thread: what it returned, or its panic as an error.
    fn join(&mut self) -> Result<Option<PathBuf>> {
        match self.thread.take() {
            Some(t) => t
                .join()
                .unwrap_or_else(|_| Err(bag_error(&self.path, "the bag writer thread panicked"))),
            None => Ok(None),
        }
    }
}

impl<J: Job> Drop for BackgroundWriter<J> {
    /// Not finished: the thread abandons the bag (its temp file removed) before this returns.
    fn drop(&mut self) {
        self.to_writer = None;
        let _ = self.join();
    }
}

/// The thread: writes every batch in order (running the job on its items), hands its
/// buffers back, and completes the bag on [`ToWriter::Finish`]; a closed channel without it
/// drops the bag unfinished.
fn write_batches<J: Job>(
    mut w: BagWriter,
    mut job: J,
    inbox: Receiver<ToWriter<J::Item>>,
    give_back: mpsc::Sender<Batch<J::Item>>,
) -> Result<Option<PathBuf>> {
    for m in inbox {
        match m {
            ToWriter::Batch(mut batch) => {
                let mut start = 0;
                for e in batch.entries.drain(..) {
                    match e {
                        Entry::Record {
                            topic,
                            log_time_ns,
                            publish_time_ns,
                            end,
                        } => {
                            let data = batch.bytes.get(start..end).unwrap_or_default();
                            w.write_raw_published(topic, log_time_ns, publish_time_ns, data)?;
                            start = end;
                        }
                        Entry::Item(item) => job.run(item, &mut w)?,
                    }
                }
                batch.bytes.clear();
                // (The caller may have gone; the buffers are then simply dropped.)
                let _ = give_back.send(batch);
            }
            ToWriter::Finish => return w.finish().map(Some),
        }
    }
    Ok(None)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bag::WriterOptions;
    use crate::msgs::Clock;

    /// A write the thread refuses (here an unregistered topic) comes back from the next
    /// hand-over or from `finish`, naming the bag, and no bag is left behind.
    #[test]
    fn the_threads_error_reaches_the_caller_and_no_bag_is_left() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("e.mcap");
        let mut w = BagWriter::create(&path, WriterOptions::default()).unwrap();
        let id = w.add_topic_for::<Clock>("/clock", &[]).unwrap();
        let mut bg = BackgroundWriter::start(w).unwrap();
        bg.write(id, 1, &Clock::default()).unwrap();
        bg.write_raw_published(TopicId(999), 2, 2, &[0, 1, 0, 0])
            .unwrap();
        let err = bg.finish().unwrap_err().to_string();
        assert!(err.contains("unknown topic id 999"), "{err}");
        assert!(err.contains("e.mcap"), "{err}");
        assert!(!path.exists());
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
    }
}
