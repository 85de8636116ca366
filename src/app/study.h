// gsbump app: `gsbump study --scene S --out DIR`, the material of docs/study/ for any
// scene: per-triangle frames from the frame capture as CSV, the intermediate images
// (height map, normal map, shaded paths, normal-map view, tangent frames, handedness,
// difference heat maps, the normalization cube map's error) and an index.html that lays
// them out.
#pragma once

#include <string>
#include <vector>

#include <gsbump/core/path.h>

#include "app/args.h"

namespace gsb {

// The images `study` writes, in the order index.html shows them (file name, caption).
struct StudyImage {
  std::string file, caption;
};
std::vector<StudyImage> studyImageList();
// The files of a method's shaded image and frame lines ("shaded-up.png", "view-frames-up.png";
// gs's lines are "view-frames.png").
std::string studyShadedFile(Path p);
std::string studyFramesFile(Path p);

// Exit 0; 2 on bad options (nothing is written); 3 without a GL context; 1 on GL failures.
int runStudy(const Args& args);

}  // namespace gsb
