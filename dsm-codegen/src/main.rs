//! `dsm-codegen`: print or write the generated kernels for inspection.
#![forbid(unsafe_code)]

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

const HELP: &str = "\
dsm-codegen: generate the dynamic stiffness kernels of dsm (the same code `cargo build` includes)

USAGE:
    dsm-codegen [--list | --latency | --print [NAME] | --out DIR]

OPTIONS:
    --list         list the generated kernels
    --latency      the critical path of every generated function (cycles, see dsm_codegen::latency)
    --print        print the whole generated file to stdout (the default)
    --print NAME   print only the kernel NAME (for example k4_timoshenko_hyperbolic)
    --out DIR      write the generated files into DIR (the committed copy:
                   --out dsm-runtime/src/kernels/)
    -h, --help     this help
";

fn main() -> ExitCode {
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    match run(&mut out).and_then(|code| out.flush().map(|()| code)) {
        Ok(code) => code,
        // A closed pipe (`dsm-codegen --latency | head`) is the reader's way to say "enough".
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("dsm-codegen: cannot write output: {e}");
            ExitCode::FAILURE
        }
    }
}

/// Runs the command line, writing to `out`; the exit code, or the error writing `out`.
fn run(out: &mut impl Write) -> std::io::Result<ExitCode> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let files = match dsm_codegen::generate() {
        Ok(f) => f,
        Err(e) => {
            eprintln!("dsm-codegen: {e}");
            return Ok(ExitCode::FAILURE);
        }
    };
    match args
        .iter()
        .map(String::as_str)
        .collect::<Vec<_>>()
        .as_slice()
    {
        [] | ["--print"] => {
            for f in &files {
                write!(out, "{}", f.contents)?;
            }
        }
        ["-h"] | ["--help"] => write!(out, "{HELP}")?,
        ["--latency"] => {
            writeln!(out, "kernel: critical path, of it after the last transcendental, operations (cycles, dsm_codegen::latency)")?;
            for f in &files {
                match dsm_codegen::latency::critical_paths(&f.contents) {
                    Ok(paths) => {
                        for (name, p) in paths {
                            writeln!(out, "{name}: {} {} {}", p.total, p.tail(), p.operations)?;
                        }
                    }
                    Err(e) => {
                        eprintln!("dsm-codegen: cannot parse {}: {e}", f.name);
                        return Ok(ExitCode::FAILURE);
                    }
                }
            }
        }
        ["--list"] => {
            for f in &files {
                for k in &f.kernels {
                    writeln!(out, "{k}")?;
                }
            }
        }
        ["--print", name] => {
            let mut found = false;
            for f in &files {
                if let Some(text) = extract(&f.contents, name) {
                    write!(out, "{text}")?;
                    found = true;
                }
            }
            if !found {
                eprintln!("dsm-codegen: no kernel `{name}` (see --list)");
                return Ok(ExitCode::from(2));
            }
        }
        ["--out", dir] => {
            let dir = PathBuf::from(dir);
            if let Err(e) = std::fs::create_dir_all(&dir) {
                eprintln!("dsm-codegen: cannot create {}: {e}", dir.display());
                return Ok(ExitCode::FAILURE);
            }
            for f in &files {
                let path = dir.join(&f.name);
                if let Err(e) = std::fs::write(&path, &f.contents) {
                    eprintln!("dsm-codegen: cannot write {}: {e}", path.display());
                    return Ok(ExitCode::FAILURE);
                }
                writeln!(out, "{}", path.display())?;
            }
        }
        _ => {
            eprintln!("dsm-codegen: unknown arguments {args:?}\n\n{HELP}");
            return Ok(ExitCode::from(2));
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// The text of `pub fn NAME` with its doc comments, from the generated file.
fn extract(contents: &str, name: &str) -> Option<String> {
    let sig = format!("pub fn {name}(");
    let start = contents.find(&sig)?;
    let doc_start = contents[..start]
        .lines()
        .rev()
        .take_while(|l| l.trim_start().starts_with("///") || l.trim_start().starts_with("#["))
        .map(|l| l.len() + 1)
        .sum::<usize>();
    let from = start - doc_start.min(start);
    let line_start = contents[..start].rfind('\n').map(|i| i + 1).unwrap_or(0);
    let from = from.min(line_start);
    let rest = &contents[start..];
    let end = rest.find("\n}\n").map(|i| start + i + 3)?;
    Some(contents[from..end].to_string())
}
