//! rosbag2's sqlite3 storage (`.db3`, Humble's default) read through rusqlite: table
//! `topics` (id, name, type, serialization_format, and from schema 2 on offered_qos_profiles,
//! from schema 4 on type_description_hash), `messages` (id, topic_id, timestamp, data),
//! optional `message_definitions` (schema 4: the `ros2msg` text per type) and `metadata`
//! (the bag's metadata.yaml text). Messages come in (timestamp, id) order, a page at a time
//! (keyset paging, so memory does not grow with the bag); the database is opened read-only.

use super::bag_error;
use super::reader::BagMessage;
use crate::error::{Error, Result};
use rusqlite::{Connection, OpenFlags, OptionalExtension};
use std::collections::{HashMap, VecDeque};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// First bytes of every SQLite 3 database file.
pub(crate) const MAGIC: &[u8] = b"SQLite format 3\0";

/// Messages fetched per query.
const PAGE: i64 = 4096;

/// One topic row.
#[derive(Debug, Clone)]
pub(crate) struct DbTopic {
    pub name: String,
    pub ros_type: String,
    pub serialization_format: String,
    pub offered_qos_profiles: String,
    pub schema_text: Option<String>,
}

/// One open `.db3` file and its position in (timestamp, id) order.
pub(crate) struct DbFile {
    pub path: PathBuf,
    conn: Connection,
    /// Topic rows by id, with the shared names handed to messages.
    pub topics: Vec<(i64, DbTopic)>,
    names: HashMap<i64, (Arc<str>, Arc<str>)>,
    /// `ros_distro` of the `schema` table, if any.
    pub ros_distro: Option<String>,
    /// Text of the `metadata` table (newest row), if any.
    pub metadata: Option<String>,
    page: VecDeque<BagMessage>,
    /// Last (timestamp, id) handed out; `None` before the first page.
    cursor: Option<(i64, i64)>,
    done: bool,
}

fn db_err(path: &Path, what: &str, e: rusqlite::Error) -> Error {
    bag_error(path, format!("sqlite3 storage: {what}: {e}"))
}

fn has_table(conn: &Connection, name: &str) -> rusqlite::Result<bool> {
    conn.query_row(
        "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = ?1",
        [name],
        |r| r.get::<_, i64>(0),
    )
    .map(|n| n > 0)
}

fn columns(conn: &Connection, table: &str) -> rusqlite::Result<Vec<String>> {
    let mut st = conn.prepare(&format!("PRAGMA table_info({table})"))?;
    let rows = st.query_map([], |r| r.get::<_, String>(1))?;
    rows.collect()
}

impl DbFile {
    /// Opens `read` (already checked to start with the SQLite magic) read-only; errors
    /// name `path` (the file as listed, before any decompression).
    pub fn open_as(read: &Path, path: &Path) -> Result<Self> {
        let flags = OpenFlags::SQLITE_OPEN_READ_ONLY | OpenFlags::SQLITE_OPEN_NO_MUTEX;
        let conn =
            Connection::open_with_flags(read, flags).map_err(|e| db_err(path, "cannot open", e))?;
        let e = |what: &'static str| move |err| db_err(path, what, err);
        for table in ["topics", "messages"] {
            if !has_table(&conn, table).map_err(e("cannot read the table list"))? {
                return Err(bag_error(
                    path,
                    format!("sqlite3 storage: no '{table}' table: not a rosbag2 .db3 file"),
                ));
            }
        }
        let cols = columns(&conn, "topics").map_err(e("cannot read table topics"))?;
        for c in ["id", "name", "type", "serialization_format"] {
            if !cols.iter().any(|x| x == c) {
                return Err(bag_error(
                    path,
                    format!("sqlite3 storage: table topics has no column '{c}'"),
                ));
            }
        }
        let mcols = columns(&conn, "messages").map_err(e("cannot read table messages"))?;
        for c in ["id", "topic_id", "timestamp", "data"] {
            if !mcols.iter().any(|x| x == c) {
                return Err(bag_error(
                    path,
                    format!("sqlite3 storage: table messages has no column '{c}'"),
                ));
            }
        }
        let qos_col = if cols.iter().any(|x| x == "offered_qos_profiles") {
            "offered_qos_profiles"
        } else {
            "''"
        };
        let mut definitions: HashMap<String, String> = HashMap::new();
        if has_table(&conn, "message_definitions").map_err(e("cannot read the table list"))? {
            let mut st = conn
                .prepare(
                    "SELECT topic_type, encoding, encoded_message_definition \
                     FROM message_definitions ORDER BY id",
                )
                .map_err(e("cannot read table message_definitions"))?;
            let rows = st
                .query_map([], |r| {
                    Ok((
                        r.get::<_, String>(0)?,
                        r.get::<_, String>(1)?,
                        r.get::<_, String>(2)?,
                    ))
                })
                .map_err(e("cannot read table message_definitions"))?;
            for row in rows {
                let (ty, enc, text) = row.map_err(e("cannot read table message_definitions"))?;
                if enc == super::SCHEMA_ENCODING && !text.is_empty() {
                    definitions.entry(ty).or_insert(text);
                }
            }
        }
        let mut topics = Vec::new();
        {
            let sql = format!(
                "SELECT id, name, type, serialization_format, {qos_col} FROM topics ORDER BY id"
            );
            let mut st = conn.prepare(&sql).map_err(e("cannot read table topics"))?;
            let rows = st
                .query_map([], |r| {
                    Ok((
                        r.get::<_, i64>(0)?,
                        r.get::<_, String>(1)?,
                        r.get::<_, String>(2)?,
                        r.get::<_, String>(3)?,
                        r.get::<_, String>(4)?,
                    ))
                })
                .map_err(e("cannot read table topics"))?;
            for row in rows {
                let (id, name, ros_type, fmt, qos) = row.map_err(e("cannot read table topics"))?;
                let schema_text = definitions.get(&ros_type).cloned();
                topics.push((
                    id,
                    DbTopic {
                        name,
                        ros_type,
                        serialization_format: fmt,
                        offered_qos_profiles: qos,
                        schema_text,
                    },
                ));
            }
        }
        let names = topics
            .iter()
            .map(|(id, t)| {
                (
                    *id,
                    (Arc::from(t.name.as_str()), Arc::from(t.ros_type.as_str())),
                )
            })
            .collect();
        let ros_distro = if has_table(&conn, "schema").map_err(e("cannot read the table list"))? {
            conn.query_row("SELECT ros_distro FROM schema LIMIT 1", [], |r| {
                r.get::<_, String>(0)
            })
            .optional()
            .ok()
            .flatten()
        } else {
            None
        };
        let metadata = if has_table(&conn, "metadata").map_err(e("cannot read the table list"))? {
            conn.query_row(
                "SELECT metadata FROM metadata ORDER BY id DESC LIMIT 1",
                [],
                |r| r.get::<_, String>(0),
            )
            .optional()
            .ok()
            .flatten()
        } else {
            None
        };
        Ok(DbFile {
            path: path.to_path_buf(),
            conn,
            topics,
            names,
            ros_distro,
            metadata,
            page: VecDeque::new(),
            cursor: None,
            done: false,
        })
    }

    /// Fetches the next page of messages after the cursor.
    fn fill(&mut self) -> Result<()> {
        let path = self.path.clone();
        let e = |err| db_err(&path, "cannot read messages", err);
        let (sql, after) = match self.cursor {
            None => (
                "SELECT timestamp, id, topic_id, data FROM messages \
                 ORDER BY timestamp, id LIMIT ?1",
                None,
            ),
            Some(c) => (
                "SELECT timestamp, id, topic_id, data FROM messages \
                 WHERE (timestamp, id) > (?2, ?3) ORDER BY timestamp, id LIMIT ?1",
                Some(c),
            ),
        };
        let mut st = self.conn.prepare_cached(sql).map_err(e)?;
        let mut rows = match after {
            None => st.query(rusqlite::params![PAGE]).map_err(e)?,
            Some((t, id)) => st.query(rusqlite::params![PAGE, t, id]).map_err(e)?,
        };
        let mut n = 0;
        while let Some(row) = rows.next().map_err(e)? {
            let ts: i64 = row.get(0).map_err(e)?;
            let id: i64 = row.get(1).map_err(e)?;
            let topic_id: i64 = row.get(2).map_err(e)?;
            let data: Vec<u8> = row.get(3).map_err(e)?;
            n += 1;
            self.cursor = Some((ts, id));
            let Some((topic, ros_type)) = self.names.get(&topic_id) else {
                return Err(bag_error(
                    &path,
                    format!("message {id} at {ts} ns has topic_id {topic_id}, which table topics does not list"),
                ));
            };
            let log_time_ns = u64::try_from(ts).map_err(|_| {
                bag_error(&path, format!("message {id} has a negative timestamp {ts}"))
            })?;
            self.page.push_back(BagMessage {
                topic: topic.clone(),
                ros_type: ros_type.clone(),
                log_time_ns,
                publish_time_ns: log_time_ns,
                sequence: 0,
                data,
            });
        }
        if n < PAGE {
            self.done = true;
        }
        Ok(())
    }

    /// The next message of this file in timestamp order.
    pub fn next_message(&mut self) -> Result<Option<BagMessage>> {
        if self.page.is_empty() && !self.done {
            self.fill()?;
        }
        Ok(self.page.pop_front())
    }
}
