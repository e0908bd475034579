//! glTF import from arbitrary bytes (JSON or GLB, embedded buffers only:
//! no base folder, so nothing is read from disk). Import must return
//! Ok or Err, never panic; a scene it returns that passes validation must
//! also survive what a volume does with it (BVH and shading buffers).
#![no_main]

use ddgi::bvh::SceneBvh;
use ddgi::scene::gltf;
use ddgi::shade::ShadeBuffers;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(imported) = gltf::from_slice(data, None) else {
        return;
    };
    if let Ok((scene, _)) = imported.scene.validate() {
        let _ = scene.bounds();
        let _ = SceneBvh::build(&scene);
        let _ = ShadeBuffers::from_scene(&scene);
    }
});
