#include <cstdio>
#include <cstring>

#include "datasets/synthetic/generator.h"
#include "src/cli/args.h"
#include "src/cli/commands.h"

namespace bench {

int cmdSynth(int argc, char** argv) {
  if (wantsHelp(argc, argv)) {
    std::printf(
        "bench synth OUT_DIR [--scene corridor|courtyard] [--frames 120] [--width 640] [--height 480] [--fps 30]\n"
        "                    [--focal 525] [--seed 1] [--image-noise SIGMA] [--depth-noise SIGMA_AT_1M]\n\n"
        "Renders a synthetic scene (TUM RGB-D layout, mesh.ply; doors.cao for the corridor) into OUT_DIR.\n"
        "  corridor   the embedded default: a walk down a corridor with doors (RGB-D, a door model)\n"
        "  courtyard  the loop-heavy SfM scene: one loop inside a yard of windowed facades, its last views\n"
        "             seeing the wall its first saw; defaults --frames 30 --width 1920 --height 1280\n"
        "--focal is in pixels for a 640-pixel-wide image and scales with --width (fx = focal x width / 640;\n"
        "intrinsics.txt holds the result).\n");
    return 0;
  }
  const Args a(argc, argv, 2, {}, {"scene", "frames", "width", "height", "fps", "focal", "seed", "image-noise", "depth-noise"});
  if (a.positional().size() != 1) throw Error("usage: bench synth OUT_DIR [options] (bench synth --help)");
  SyntheticOptions o = SyntheticOptions::defaultsFor(a.text("scene", "corridor"));
  o.frames = static_cast<int>(a.integer("frames", o.frames, 1, 1000000));
  o.width = static_cast<int>(a.integer("width", o.width, 1, 100000));
  o.height = static_cast<int>(a.integer("height", o.height, 1, 100000));
  o.fps = a.number("fps", o.fps);
  o.focal = a.number("focal", o.focal);
  o.seed = static_cast<unsigned>(a.integer("seed", o.seed, 0, 4294967295LL));
  o.image_noise = a.number("image-noise", o.image_noise);
  o.depth_noise = a.number("depth-noise", o.depth_noise);
  o.validate("");
  generateSynthetic(a.positional()[0], o);
  std::fprintf(stderr, "wrote %d frames of the %s to %s\n", o.frames, o.scene.c_str(), a.positional()[0].c_str());
  return 0;
}

}  // namespace bench
