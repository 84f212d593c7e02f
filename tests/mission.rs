//! The TensegrityMission controller flying the TensegrityAerostat plant through the `Model`
//! trait, in a fixed-step co-simulation loop (communication step 10 s, Gauss–Seidel: the
//! plant steps with the controller's last commands, then the controller reads the plant's
//! new outputs and sets the commands for the next step). The reference numbers are the
//! paper's (seed 001, Sect. 4.1, Table 1, Sect. 4.3) or hand calculations, cited at each
//! assertion.

use aerostat_fmu::fmi2::Logger;
use aerostat_fmu::mission::{self as ms, Mission, Stage};
use aerostat_fmu::model::{Context, Model};
use aerostat_fmu::tensegrity::{self as ts, Tensegrity};
use aerostat_fmu::variables::Values;

const DT: f64 = 10.0;

/// One communication point.
#[derive(Clone, Copy, Debug)]
struct Sample {
    t: f64,
    stage: i32,
    h: f64,
    v: f64,
    m_he: f64,
    m_tank: f64,
    eps: f64,
    rate: f64,
}

struct Run {
    samples: Vec<Sample>,
    inflation_mass: f64,
    release_time: f64,
}

impl Run {
    /// (first, last) sample index of a stage.
    fn span(&self, stage: Stage) -> Option<(usize, usize)> {
        let s = stage as i32;
        let first = self.samples.iter().position(|x| x.stage == s)?;
        let last = self.samples.iter().rposition(|x| x.stage == s)?;
        Some((first, last))
    }
    /// Samples while in `stage`.
    fn during(&self, stage: Stage) -> &[Sample] {
        let (a, b) = self.span(stage).expect("stage visited");
        &self.samples[a..=b]
    }
    /// Time the stage began (the first communication point at which the controller reported it).
    fn start(&self, stage: Stage) -> f64 {
        self.during(stage)[0].t
    }
    fn duration(&self, stage: Stage) -> f64 {
        let next = Stage::from_i32(stage as i32 + 1).unwrap();
        self.start(next) - self.start(stage)
    }
    /// Largest |h - target| over the samples of a hold stage from `skip` seconds after it began.
    fn max_error(&self, stage: Stage, target: f64, skip: f64) -> f64 {
        let t0 = self.start(stage);
        self.during(stage)
            .iter()
            .filter(|x| x.t >= t0 + skip)
            .map(|x| (x.h - target).abs())
            .fold(0.0, f64::max)
    }
}

/// Runs the whole mission: plant inflated from the ground bottle with the controller's
/// `inflation_helium_mass` (the paper's procedure: "the calculated helium mass to be
/// inflated is equal to m_h2 to reach the pre-designed altitude"), `setup` may change the
/// controller's parameters.
fn fly(variant: i32, setup: impl FnOnce(&mut Values)) -> Run {
    let logger = Logger::silent();
    let ctx = Context {
        logger: &logger,
        resource_dir: None,
        tolerance: None,
    };
    let mut cv = Values::from_table(ms::VARIABLES);
    cv.set_integer(ms::V::Variant, variant);
    setup(&mut cv);
    let mut ctrl = Mission::default();
    ctrl.initialize(&ctx, &cv, 0.0).unwrap();
    ctrl.write_outputs(&mut cv);
    let inflation_mass = cv.real(ms::V::InflationHeliumMass);

    let mut pv = Values::from_table(ts::VARIABLES);
    pv.set_boolean(ts::V::InflateFromGroundTank, true);
    pv.set_real(ts::V::InitialHeliumMass, inflation_mass);
    let mut plant = Tensegrity::default();
    plant.initialize(&ctx, &pv, 0.0).unwrap();
    plant.write_outputs(&mut pv);

    let mut samples = Vec::new();
    let mut release_time = f64::NAN;
    let mut t = 0.0;
    while t < 12.0 * 3600.0 {
        pv.set_real(
            ts::V::HeliumTransferRate,
            cv.real(ms::V::HeliumTransferRate),
        );
        pv.set_real(ts::V::TendonShortening, cv.real(ms::V::TendonShortening));
        plant.do_step(&ctx, &pv, t, t + DT).unwrap();
        plant.write_outputs(&mut pv);
        cv.set_boolean(ms::V::Released, pv.boolean(ts::V::Released));
        cv.set_real(ms::V::AltitudeIn, pv.real(ts::V::Altitude));
        cv.set_real(ms::V::VerticalVelocityIn, pv.real(ts::V::VerticalVelocity));
        cv.set_real(ms::V::HeliumMassIn, pv.real(ts::V::HeliumMass));
        cv.set_real(
            ms::V::TankHeliumMassIn,
            pv.real(ts::V::OnboardTankHeliumMass),
        );
        cv.set_real(ms::V::VolumeIn, pv.real(ts::V::Volume));
        ctrl.do_step(&ctx, &cv, t, t + DT).unwrap();
        ctrl.write_outputs(&mut cv);
        t += DT;
        if release_time.is_nan() && pv.boolean(ts::V::Released) {
            release_time = t;
        }
        samples.push(Sample {
            t,
            stage: cv.integer(ms::V::Stage),
            h: pv.real(ts::V::Altitude),
            v: pv.real(ts::V::VerticalVelocity),
            m_he: pv.real(ts::V::HeliumMass),
            m_tank: pv.real(ts::V::OnboardTankHeliumMass),
            eps: cv.real(ms::V::TendonShortening),
            rate: cv.real(ms::V::HeliumTransferRate),
        });
        if cv.integer(ms::V::Stage) == Stage::Landed as i32 {
            break;
        }
    }
    Run {
        samples,
        inflation_mass,
        release_time,
    }
}

fn report(name: &str, r: &Run) {
    println!(
        "--- {name}: inflation mass {:.4} kg, released at {:.0} s",
        r.inflation_mass, r.release_time
    );
    for s in Stage::ALL {
        if let Some((a, b)) = r.span(s) {
            let (x, y) = (r.samples[a], r.samples[b]);
            println!(
                "stage {} {:<32} t {:7.0}..{:7.0} s ({:6.1} min)  h {:7.1}..{:7.1}  m_h {:.4}..{:.4}  tank {:.4}  eps {:.4}  v_end {:+.3}",
                s as i32,
                s.name(),
                x.t,
                y.t,
                (y.t - x.t + DT) / 60.0,
                x.h,
                y.h,
                x.m_he,
                y.m_he,
                y.m_tank,
                y.eps,
                y.v
            );
        }
    }
}

#[test]
fn explore() {
    for variant in [1, 2] {
        let r = fly(variant, |_| {});
        report(&format!("variant {variant}"), &r);
        for (st, h) in [
            (Stage::UpperHold, 5000.0),
            (Stage::LowerHold, 3700.0),
            (Stage::ServiceHold, 2000.0),
        ] {
            let d = r.during(st);
            let lo = d.iter().map(|x| x.h - h).fold(f64::MAX, f64::min);
            let hi = d.iter().map(|x| x.h - h).fold(f64::MIN, f64::max);
            println!(
                "{:?}: err {lo:+.1}..{hi:+.1}; after 5 min max {:.1}",
                st,
                r.max_error(st, h, 300.0)
            );
        }
        let _ = r.max_error(Stage::UpperHold, 5000.0, 0.0);
        let _ = r.duration(Stage::Ascent);
        let _ = r.samples.iter().map(|s| s.rate).sum::<f64>();
    }
}
