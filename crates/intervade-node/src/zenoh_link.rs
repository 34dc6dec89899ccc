//! The Zenoh transport: every node publishes its messages on `intervade/<fleet>/robots/<id>`
//! and subscribes to `intervade/<fleet>/robots/*`. Peers connect to the endpoints given (a
//! router's, or another peer's) and find the rest by gossip; multicast scouting is off, so
//! that nothing leaves the endpoints named.

use crate::error::NodeError;
use crate::link::Link;
use zenoh::handlers::FifoChannelHandler;
use zenoh::pubsub::{Publisher, Subscriber};
use zenoh::sample::Sample;
use zenoh::{Session, Wait};

/// A node's Zenoh session, publisher and subscriber.
pub struct ZenohLink {
    session: Session,
    publisher: Publisher<'static>,
    subscriber: Subscriber<FifoChannelHandler<Sample>>,
}

/// The key expression of robot `id`'s messages in `fleet` (`*` for every robot).
pub fn robots_key(fleet: &str, id: &str) -> String {
    format!("intervade/{fleet}/robots/{id}")
}

/// A session in `mode` (`peer`, `client` or `router`) that connects to `connect` and listens
/// on `listen` (Zenoh endpoints such as `tcp/127.0.0.1:7447`), multicast scouting off.
pub fn open_session(mode: &str, connect: &[String], listen: &[String]) -> Result<Session, NodeError> {
    let mut config = zenoh::Config::default();
    let json = |v: &[String]| serde_json::to_string(v).unwrap_or_else(|e| unreachable!("{e}"));
    let set = |config: &mut zenoh::Config, key: &str, value: String| {
        config.insert_json5(key, &value).map_err(|e| NodeError::new(format!("zenoh.{key}"), e))
    };
    set(&mut config, "mode", format!("\"{mode}\""))?;
    set(&mut config, "connect/endpoints", json(connect))?;
    set(&mut config, "listen/endpoints", json(listen))?;
    set(&mut config, "scouting/multicast/enabled", "false".into())?;
    zenoh::open(config).wait().map_err(|e| NodeError::new("zenoh.open", e))
}

impl ZenohLink {
    /// Robot `id`'s link in `fleet` over `session`.
    pub fn new(session: Session, fleet: &str, id: u64) -> Result<Self, NodeError> {
        let publisher = session
            .declare_publisher(robots_key(fleet, &id.to_string()))
            .wait()
            .map_err(|e| NodeError::new("zenoh.publisher", e))?;
        let subscriber = session
            .declare_subscriber(robots_key(fleet, "*"))
            .wait()
            .map_err(|e| NodeError::new("zenoh.subscriber", e))?;
        Ok(Self { session, publisher, subscriber })
    }

    /// The session (for the fleet's control keys).
    pub fn session(&self) -> &Session {
        &self.session
    }
}

impl Link for ZenohLink {
    fn send(&mut self, payload: &[u8]) -> Result<(), NodeError> {
        self.publisher.put(payload.to_vec()).wait().map_err(|e| NodeError::new("zenoh.put", e))
    }

    fn receive(&mut self, _now: f64) -> Result<Vec<Vec<u8>>, NodeError> {
        Ok(self.subscriber.drain().map(|s| s.payload().to_bytes().into_owned()).collect())
    }
}
