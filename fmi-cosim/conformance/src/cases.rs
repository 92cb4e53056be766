//! The bookkeeping of a group: the cases it checked and the ones it could not run, with why.

use crate::host::{Host, ERROR};

#[derive(Default)]
pub struct Cases {
    count: usize,
    skipped: Vec<String>,
}

impl Cases {
    /// `status` must be `expected`; an error must have come with a log line naming the
    /// instance (FMI 2.0; FMI 3.0's callback names none), through this host's environment,
    /// containing `needle`.
    pub fn check(
        &mut self,
        host: &Host,
        instance: &str,
        label: &str,
        status: u32,
        expected: u32,
        needle: &str,
    ) {
        self.count += 1;
        assert_eq!(status, expected, "{label}: status; log {:?}", host.lines());
        if expected == ERROR {
            assert!(
                host.logged_error(instance, &[needle]),
                "{label}: no error line with {needle:?} for {instance}: {:?}",
                host.lines()
            );
        }
        host.clear();
    }

    /// A call the FMU cannot attribute to any instance: the status alone, and no crash.
    pub fn check_silent(&mut self, host: &Host, label: &str, status: u32) {
        self.count += 1;
        assert_eq!(status, ERROR, "{label}");
        assert!(host.lines().is_empty(), "{label}: {:?}", host.lines());
    }

    /// A case checked by the group itself.
    pub fn passed(&mut self) {
        self.count += 1;
    }

    /// A case the subject gives nothing to run on: a model without the variable or the fact
    /// it needs.
    pub fn skip(&mut self, why: String) {
        self.skipped.push(why);
    }

    /// Ends the group: it ran cases, or said for each model why it could not.
    pub fn finish(self, group: &str) {
        for why in &self.skipped {
            eprintln!("{group}: skipped: {why}");
        }
        assert!(
            self.count > 0 || !self.skipped.is_empty(),
            "{group} ran no case and skipped none"
        );
    }
}
