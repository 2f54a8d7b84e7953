//! DDS domain ids for tests that no concurrent run (another test thread, another `cargo
//! test`, another worktree) can share: each id is held by binding the abstract Unix socket
//! `wheel-reconfig-dds-domain-<id>`, which the kernel gives to one process at a time and
//! frees when the holder exits, however it exits (no stale lock files).

use std::os::linux::net::SocketAddrExt;
use std::os::unix::net::{SocketAddr, UnixListener};

/// A domain id held until dropped.
pub struct Domain {
    pub id: u16,
    _lock: UnixListener,
}

/// The lowest free domain id in 1..=232 (0 is left to manual runs).
pub fn domain() -> Domain {
    for id in 1..=232u16 {
        let name = format!("wheel-reconfig-dds-domain-{id}");
        let Ok(addr) = SocketAddr::from_abstract_name(name.as_bytes()) else {
            continue;
        };
        if let Ok(lock) = UnixListener::bind_addr(&addr) {
            return Domain { id, _lock: lock };
        }
    }
    panic!("all DDS domain ids 1-232 are held by other test runs");
}
