// retrace_fuzz_world_json: world file bytes through loadWorldFromJson() (hardware/sim/WorldLoader),
// as `retrace world check`, `render`, `teach --world` and the window load a world. Image textures
// resolve against an empty scratch folder.
//
// Invariant: a world it accepts can be written back, and loading what was written gives a world
// again (docs/world-format.md: "loading the result gives an equal World").
#include <QJsonDocument>
#include <cstdio>
#include <cstdlib>

#include "hardware/sim/WorldLoader.h"
#include "tests/fuzz/FuzzScratch.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace retrace;
  static const QString base = fuzz::scratchDir();
  sim::WorldError error;
  const auto world =
      sim::loadWorldFromJson(fuzz::bytesOf(data, size), QStringLiteral("fuzz.json"), base, &error);
  if (!world) {
    if (error.problem.isEmpty()) {
      std::fprintf(stderr, "retrace_fuzz_world_json: refused without a problem\n");
      std::abort();
    }
    fuzz::note(QStringLiteral("refused: ") + error.message());
    return 0;
  }
  fuzz::note(QStringLiteral("accepted"));
  const QByteArray written = QJsonDocument(sim::worldToJson(*world, base)).toJson();
  sim::WorldError again;
  if (!sim::loadWorldFromJson(written, QStringLiteral("written.json"), base, &again)) {
    std::fprintf(stderr, "retrace_fuzz_world_json: an accepted world, written, is refused: %s\n",
                 qPrintable(again.message()));
    std::abort();
  }
  return 0;
}
