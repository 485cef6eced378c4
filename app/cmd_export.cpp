// `dismantle export FILE --shrunk|--original -o OUT.obj [--model PATH]`: the meshes in world
// placement, one `o NAME` per part (SPEC §6). FILE is a static-information file (it records its
// model, which is reloaded and checked against the recorded hash); for --original a model file
// works too. The OBJ is written atomically.
#include <sstream>

#include "app/args.h"
#include "app/load_options_arg.h"
#include "app/static_info_cli.h"
#include "engine/core/error.h"
#include "engine/io/child_reader.h"
#include "engine/io/load.h"
#include "engine/io/obj_writer.h"
#include "engine/store/atomic_file.h"
#include "engine/store/static_info_file.h"

namespace dismantle::app {

int runExport(const std::vector<std::string>& argv) {
  Args args(expandShortOptions(argv), withLoadOptions({"output", "model"}), {"shrunk", "original"});
  if (args.positionals().size() != 1) throw UsageError{"export needs exactly one FILE"};
  if (args.flag("shrunk") == args.flag("original")) throw UsageError{"export needs exactly one of --shrunk and --original"};
  const auto out = args.value("output");
  if (!out) throw UsageError{"export needs -o OUT.obj"};
  const std::string& file = args.positionals()[0];

  std::ostringstream obj;
  if (isStaticInfoFile(file)) {
    const StaticInfo info = readStaticInfo(file);
    const Assembly as = loadModelFor(info, file, args.value("model"), tessellationArg(args));
    if (args.flag("shrunk")) writeObj(obj, as, info.shrunkShapes);
    else writeObj(obj, as);
  } else {
    if (args.flag("shrunk"))
      throw InputError(file, "not a static-information file: --shrunk needs the output of `dismantle preprocess`");
    if (args.value("model")) throw UsageError{"--model only applies to a static-information FILE"};
    writeObj(obj, loadAssemblyCrashProof(file, loadOptionsFor(tessellationArg(args), file)));
  }
  store::writeFileAtomically(*out, obj.str());
  return 0;
}

}  // namespace dismantle::app
