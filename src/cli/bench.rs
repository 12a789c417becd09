//! `causeway bench perception`: run the perception benchmark and print its report.

use super::perceive::Format;
use crate::perception::bench;
use clap::{Args, Subcommand};

#[derive(Subcommand)]
pub enum BenchTarget {
    /// Random scenes: cell/orientation accuracy, recognition accuracy and confusion, stage times.
    Perception(PerceptionBench),
    /// The C+ performance instances, beside the peer's times.
    Cplus(super::bench_cplus::CplusBench),
}

#[derive(Args)]
pub struct PerceptionBench {
    #[arg(long, default_value_t = 200)]
    pub scenes: usize,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    #[arg(long, value_enum, default_value = "text")]
    pub format: Format,
}

pub fn run(target: BenchTarget) -> Result<(), String> {
    let args = match target {
        BenchTarget::Perception(a) => a,
        BenchTarget::Cplus(a) => return super::bench_cplus::run(a),
    };
    let r = bench::run(args.scenes, args.seed).map_err(|e| e.to_string())?;
    match args.format {
        Format::Json => println!("{}", serde_json::to_string_pretty(&r).map_err(|e| e.to_string())?),
        Format::Text => {
            println!("scenes {}  objects {}  valid points/frame {:.0}", r.scenes, r.objects, r.frame_points);
            println!("cell accuracy {:.2} %  orientation accuracy {:.2} %", r.cell_accuracy * 100.0, r.orientation_accuracy * 100.0);
            println!("recognition accuracy (top-1) {:.2} %", r.recognition_accuracy * 100.0);
            println!("median ms: bottom-up {:.1}  recognition (FPFH + match) {:.1}  simulate {:.1}", r.bottom_up_ms, r.recognize_ms, r.simulate_ms);
            println!("confusion (rows true, columns recognised):");
            println!("{:>9} {}", "", r.models.iter().map(|m| format!("{:>9}", m)).collect::<String>());
            for (name, row) in r.models.iter().zip(&r.confusion) {
                println!("{:>9} {}", name, row.iter().map(|c| format!("{c:>9}")).collect::<String>());
            }
        }
    }
    Ok(())
}
