//! An in-process transport for tests in virtual time: every node's sends go to every other
//! node's queue at once (faults are added by `Faulty`, as on a real transport).

use crate::error::NodeError;
use crate::link::Link;
use std::cell::RefCell;
use std::collections::VecDeque;
use std::rc::Rc;

/// The queues of a group of nodes.
#[derive(Clone, Default)]
pub struct MemoryBus(Rc<RefCell<Vec<VecDeque<Vec<u8>>>>>);

/// One node's end of a [`MemoryBus`].
pub struct MemoryLink {
    bus: MemoryBus,
    me: usize,
}

impl MemoryBus {
    /// A new node's link.
    pub fn join(&self) -> MemoryLink {
        let mut queues = self.0.borrow_mut();
        queues.push(VecDeque::new());
        MemoryLink { bus: self.clone(), me: queues.len() - 1 }
    }
}

impl Link for MemoryLink {
    fn send(&mut self, payload: &[u8]) -> Result<(), NodeError> {
        for (k, q) in self.bus.0.borrow_mut().iter_mut().enumerate() {
            if k != self.me {
                q.push_back(payload.to_vec());
            }
        }
        Ok(())
    }

    fn receive(&mut self, _now: f64) -> Result<Vec<Vec<u8>>, NodeError> {
        Ok(self.bus.0.borrow_mut()[self.me].drain(..).collect())
    }
}
