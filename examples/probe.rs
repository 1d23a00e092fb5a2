use rec_lambda::agent::QLambdaParams;
use rec_lambda::control::RecParams;
use rec_lambda::experiment::*;
fn main() {
    for kind in PolicyKind::ALL {
      for alpha in [0.1, 1.0] { for lambda in [0.0, 0.5, 0.9, 1.0] {
        for ctl in ["rec", "fixed"] {
        let control = if ctl == "rec" { ControlSpec::RecLocal(RecParams::defaults(kind.scale(), alpha)) } else { ControlSpec::Fixed { value: 0.1 } };
        let cell = CellSpec {
            environment: EnvironmentSpec::Crawler { reward_noise_sd: 1.0 },
            agent: QLambdaParams::new(alpha, 0.95, lambda).unwrap(),
            policy: PolicySpec::new(kind),
            control,
            horizon: Horizon::Steps { steps: 5000 },
            curve_bin: 1000,
        };
        let t = std::time::Instant::now();
        let s = run_cell(&cell, 1, 0..200, &|_| {});
        let c: Vec<String> = s.curve.iter().map(|b| format!("{:.2}", b[0].mean())).collect();
        println!("{:>13} {ctl:5} a={alpha} l={lambda}: {:.3} ± {:.3}  curve {:?} {:.1} Msteps/s", kind.name(), s.summary[0].mean(), s.summary[0].sem(), c, 200.0*5000.0/t.elapsed().as_secs_f64()/1e6);
      }}}
    }
}
