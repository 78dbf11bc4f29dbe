// Writes a sweep plot's four files through temporaries and gnuplot.
// Source: POSIX rename(2); gnuplot 5.4 manual (command line -e, pngcairo, svg).
#include <filesystem>
#include <map>

#include "core/io/atomic_file.h"
#include "core/io/input_error.h"
#include "scenarios/sweep/gnuplot_run.h"
#include "scenarios/sweep/sweep_plot.h"

namespace dsloc {

PlotFiles WriteSweepPlot(const std::string& png, const SweepMeta& meta,
                         const std::vector<SweepRow>& rows, const std::string& metric) {
  namespace fs = std::filesystem;
  const fs::path target(png);
  if (target.extension() != ".png") throw InputError("--plot " + png + ": expected a .png file");
  const std::string stem = target.stem().string();
  if (stem.find_first_of("\"\\\n") != std::string::npos) {
    throw InputError("--plot " + png + ": a name without quotes, backslashes or newlines");
  }
  if (!GnuplotAvailable()) throw InputError(GnuplotMissingMessage());
  const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  if (!fs::is_directory(dir)) throw InputError("--plot " + png + ": no folder " + dir.string());
  PlotFiles files;
  files.png = png;
  files.svg = (dir / (stem + ".svg")).string();
  files.gp = (dir / (stem + ".gp")).string();
  files.dat = (dir / (stem + ".dat")).string();
  const PlotScript script = SweepPlotScript(meta, rows, metric, stem);
  const std::vector<std::pair<std::string, fs::path>> outs = {
      {"png", files.png}, {"svg", files.svg}, {"gp", files.gp}, {"dat", files.dat}};
  // Symlinks are followed (the file they name is replaced); a device or FIFO is refused, since
  // the plots are renamed into place.
  std::map<std::string, fs::path> final_path, temp;
  for (const auto& [k, p] : outs) {
    const OutputTarget t = ResolveOutput(p.string());
    if (t.direct) {
      throw InputError("--plot " + png + ": cannot write " + p.string() +
                       ": plots go to regular files, not a device or FIFO");
    }
    final_path[k] = t.path;
    temp[k] = TempPathBeside(p);
  }
  auto clean = [&temp] {
    std::error_code ec;
    for (const auto& kv : temp) fs::remove(kv.second, ec);
  };
  try {
    WriteFileAtomically(temp["dat"].string(), script.dat);
    WriteFileAtomically(temp["gp"].string(), script.gp);
    RunGnuplot(dir.string(), temp["gp"].filename().string(),
               {{"dat", temp["dat"].filename().string()},
                {"png", temp["png"].filename().string()},
                {"svg", temp["svg"].filename().string()}});
    for (const auto& [k, p] : outs) fs::rename(temp[k], final_path[k]);
  } catch (...) {
    clean();
    throw;
  }
  return files;
}

}  // namespace dsloc
