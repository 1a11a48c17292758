//! Stopping long identification work from outside, without a parameter on
//! every function: a front end that can be interrupted (Python's Ctrl-C)
//! runs the work under [`interruptible`], and the loops of this crate poll
//! the hook at each sample, state, column or evaluation, returning
//! [`IdentifyError::Interrupted`] once it says stop.

use std::cell::RefCell;
use std::rc::Rc;

use crate::error::{IdentifyError, Result};

/// Whether to stop: called often, so it should throttle its own work (look
/// at the clock first).
type Hook = Rc<dyn Fn() -> bool>;

thread_local! {
    static HOOK: RefCell<Option<Hook>> = const { RefCell::new(None) };
}

/// Runs `work` on this thread with `stop` polled by every loop of this
/// crate; the hook before is restored after, so calls nest.
pub fn interruptible<T>(stop: impl Fn() -> bool + 'static, work: impl FnOnce() -> T) -> T {
    struct Restore(Option<Hook>);
    impl Drop for Restore {
        fn drop(&mut self) {
            let before = self.0.take();
            HOOK.with(|h| *h.borrow_mut() = before);
        }
    }
    let hook: Hook = Rc::new(stop);
    let _restore = Restore(HOOK.with(|h| h.borrow_mut().replace(hook)));
    work()
}

/// [`IdentifyError::Interrupted`] when the hook of [`interruptible`] says stop.
pub(crate) fn check() -> Result<()> {
    let hook = HOOK.with(|h| h.borrow().clone());
    match hook {
        Some(stop) if stop() => Err(IdentifyError::Interrupted),
        _ => Ok(()),
    }
}
