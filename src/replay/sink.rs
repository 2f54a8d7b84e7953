//! The replay's output bag: every readable channel of the input passed through as raw bytes
//! (schema and QoS kept), then the simulated topics under the prefix (`/replay/wheel_state`,
//! `/replay/wheel_reconfig`, `/replay/pwm_setpoint`, `/replay/plant_state`) and the pictures
//! drawn from each plant state (`/replay/markers` and `/tf`, [`crate::viz::scene`]; `/tf`
//! goes under the prefix too when the input bag has one). This is the one
//! place that gives an [`Output`] its topic: a new simulated output gets its topic in
//! [`SIM_TOPICS`] and [`Sink::create`] and its write in [`Sink::emit`]. The bag appears only
//! when complete ([`BagWriter::finish`]).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use super::output::{Emit, Output};
use crate::bag::{
    BackgroundWriter, BagWriter, ChannelInfo, Job, QosProfile, TopicId, WriterOptions,
};
use crate::error::{Error, Result};
use crate::msgs::visualization::{MarkerArray, TFMessage};
use crate::msgs::{PlantState, PwmSetpoint, WheelReconfig, WheelState};
use crate::plant::geometry::Links;
use crate::viz::scene::{Scene, SceneConfig};

/// The simulated topics under the prefix, in [`Output`] order.
pub(super) const SIM_TOPICS: [&str; 4] = [
    "wheel_state",
    "wheel_reconfig",
    "pwm_setpoint",
    "plant_state",
];

/// The output bag: pass-through channels and the simulated topics, written on a thread of
/// their own ([`BackgroundWriter`]), which also draws the pictures.
pub(super) struct Sink {
    writer: Option<BackgroundWriter<Pictures>>,
    pass: BTreeMap<String, TopicId>,
    sim: Option<[TopicId; 4]>,
    /// Whether `markers` and `tf` are drawn from each plant state.
    viz: bool,
    written: u64,
}

/// `markers` and `tf` with the scene that draws them from each plant state, on the writer's
/// thread.
struct Pictures(Option<([TopicId; 2], Scene)>);

impl Job for Pictures {
    type Item = (u64, PlantState);
    fn run(&mut self, (t, state): (u64, PlantState), w: &mut BagWriter) -> Result<()> {
        if let Some((ids, scene)) = self.0.as_mut() {
            let (markers, tf) = scene.frame(&state, t);
            w.write(ids[0], t, &markers)?;
            w.write(ids[1], t, &tf)?;
        }
        Ok(())
    }
}

impl Sink {
    /// The output bag at `out` (none: nothing is written) for the input's `channels`; the
    /// simulated topics under `prefix` when something is simulated (`simulated`); `links`
    /// of the replayed rover draw its rocker.
    pub(super) fn create(
        out: Option<&Path>,
        channels: &[ChannelInfo],
        prefix: &str,
        simulated: bool,
        links: Option<Links>,
    ) -> Result<Sink> {
        let mut sink = Sink {
            writer: None,
            pass: BTreeMap::new(),
            sim: None,
            viz: false,
            written: 0,
        };
        let Some(out) = out else {
            return Ok(sink);
        };
        let sim_topics = SIM_TOPICS.map(|t| format!("{prefix}/{t}"));
        // Chunks close by size only: a replay's output is made again by replaying, so it
        // needs no recorder's loss bound, and each chunk costs a fresh zstd context.
        let options = WriterOptions {
            chunk_duration_ns: None,
            ..WriterOptions::default()
        };
        let mut w = BagWriter::create(out, options)?;
        let mut pictures = Pictures(None);
        for c in channels {
            if sim_topics.contains(&c.topic) {
                return Err(prefix_taken(&c.topic));
            }
            if c.problem.is_none() {
                let id = w.add_topic_raw(
                    &c.topic,
                    &c.ros_type,
                    &c.schema_text,
                    &c.offered_qos_profiles,
                )?;
                sink.pass.insert(c.topic.clone(), id);
            }
        }
        if simulated {
            let reliable = [QosProfile::reliable(10)];
            let latched = [QosProfile::latched(1)];
            sink.sim = Some([
                w.add_topic_for::<WheelState>(&sim_topics[0], &reliable)?,
                w.add_topic_for::<WheelReconfig>(&sim_topics[1], &latched)?,
                w.add_topic_for::<PwmSetpoint>(&sim_topics[2], &reliable)?,
                w.add_topic_for::<PlantState>(&sim_topics[3], &reliable)?,
            ]);
            let markers = format!("{prefix}/markers");
            let tf = if channels.iter().any(|c| c.topic == "/tf") {
                format!("{prefix}/tf")
            } else {
                "/tf".to_string()
            };
            if let Some(c) = channels
                .iter()
                .find(|c| c.topic == markers || c.topic == tf)
            {
                return Err(prefix_taken(&c.topic));
            }
            pictures.0 = Some((
                [
                    w.add_topic_for::<MarkerArray>(&markers, &reliable)?,
                    w.add_topic_for::<TFMessage>(&tf, &reliable)?,
                ],
                Scene::new(links, SceneConfig::default()),
            ));
            sink.viz = true;
        }
        sink.writer = Some(BackgroundWriter::start_with(w, pictures)?);
        Ok(sink)
    }

    /// Passes an input message through; whether it was written.
    pub(super) fn raw(&mut self, topic: &str, t: u64, published: u64, data: &[u8]) -> Result<bool> {
        match (self.writer.as_mut(), self.pass.get(topic)) {
            (Some(w), Some(id)) => {
                w.write_raw_published(*id, t, published, data)?;
                self.written += 1;
                Ok(true)
            }
            _ => Ok(false),
        }
    }

    /// Completes the bag: its path and the messages written, if a bag was asked for.
    pub(super) fn finish(self) -> Result<Option<(PathBuf, u64)>> {
        match self.writer {
            Some(w) => Ok(Some((w.finish()?, self.written))),
            None => Ok(None),
        }
    }
}

impl Emit for Sink {
    fn wants_messages(&self) -> bool {
        self.writer.is_some() && self.sim.is_some()
    }

    fn emit(&mut self, t: u64, out: Output<'_>) -> Result<()> {
        let (Some(w), Some(ids)) = (self.writer.as_mut(), self.sim) else {
            return Ok(());
        };
        match out {
            Output::WheelState(m) => w.write(ids[0], t, m)?,
            Output::WheelReconfig(m) => w.write(ids[1], t, m)?,
            Output::PwmSetpoint(m) => w.write(ids[2], t, m)?,
            Output::PlantState(m) => {
                w.write(ids[3], t, m)?;
                if self.viz {
                    w.send_item((t, m.clone()))?;
                    self.written += 2;
                }
            }
        }
        self.written += 1;
        Ok(())
    }
}

/// The error for a simulated topic name the input bag already uses.
fn prefix_taken(topic: &str) -> Error {
    Error::InvalidParameter {
        what: "--prefix".into(),
        value: f64::NAN,
        reason: format!(
            "the bag already has {topic}; choose another prefix for the simulated topics"
        ),
    }
}
