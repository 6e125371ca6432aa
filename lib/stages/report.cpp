#include "stages/report.hpp"

#include "core/error.hpp"
#include "core/install.hpp"
#include "io/layout.hpp"

namespace graceloop::stages {

int draw_report(const std::filesystem::path& run, const std::filesystem::path& out, const std::string& script) {
  return run_python(tool_script("report.py", script), {run.string(), "-o", out.string()});
}

Stage report_stage() {
  return {"report", [](const campaign::StageContext& c) -> campaign::StageOutcome {
            const std::filesystem::path out = c.directory / layout::run::report.path;
            if (int status = draw_report(c.directory, out, ""); status != 0)
              throw Error("report: tools/report.py ended with status " + std::to_string(status));
            return {out / "index.html", false};
          },
          {}};
}

}  // namespace graceloop::stages
