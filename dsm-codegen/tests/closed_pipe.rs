//! `dsm-codegen --latency | head` and `--print | head`: the reader closes the pipe early;
//! the generator stops with exit code 0 and says nothing on stderr.

use std::io::Read;
use std::process::{Command, Stdio};

#[test]
fn a_closed_pipe_ends_quietly() {
    for args in [&["--latency"][..], &["--print"][..]] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_dsm-codegen"))
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let mut stdout = child.stdout.take().unwrap();
        let mut first = [0u8; 64];
        stdout.read_exact(&mut first).unwrap();
        drop(stdout);
        let o = child.wait_with_output().unwrap();
        assert_eq!(o.status.code(), Some(0), "{args:?}");
        assert!(
            o.stderr.is_empty(),
            "{args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
}
