//! Weaves for tests: a sample job's weave, built the way `wovenfold build` builds it.

use wovenfold::Tile;
use wovenfold::job::Job;
use wovenfold::weave::layout::WeaveSpec;
use wovenfold::weave::{NoProgress, Weave, build};

/// The weave of the sample job `samples/NAME` (its tile, its `[weave]` section, files it names
/// resolved beside the job). Panics when the job has no `[weave]` section or does not build.
#[track_caller]
pub fn sample_weave(name: &str) -> Weave {
    let path = format!("samples/{name}");
    let job = Job::load(std::path::Path::new(&path)).unwrap();
    let params = job.tile_params().unwrap();
    let tile = Tile::new(&params).unwrap();
    let section = job.weave.clone().unwrap();
    let read = |n: &str| std::fs::read_to_string(job.resolve(n)).map_err(|e| e.to_string());
    let spec =
        WeaveSpec::from_request(&section.request(), "weave.", params.size_mm, &read).unwrap();
    build(&spec, &tile, &NoProgress).unwrap()
}
