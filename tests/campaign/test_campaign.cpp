// Campaign files: the schema is checked before anything runs; overrides merge into scenarios;
// ranks split into groups; Slurm scripts carry the array, dependencies and resources.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "campaign/campaign.hpp"
#include "campaign/lut_tables.hpp"
#include "campaign/plan.hpp"
#include "campaign/slurm.hpp"
#include "testing/testing.hpp"

using namespace graceloop;
using namespace graceloop::campaign;

namespace {

void write(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

std::string read(const std::filesystem::path& p) {
  std::stringstream ss;
  ss << std::ifstream(p).rdbuf();
  return ss.str();
}

std::string error_of(const std::filesystem::path& job) { return test::input_error_of([&] { read_campaign(job); }); }

std::filesystem::path setup(const std::string& name, const std::string& job) {
  auto dir = test::temp_dir(name);
  write(dir / "a.yaml", "name: a\nspan_days: 30\ngfr: {max_degree: 90, sampling_s: 5}\n");
  write(dir / "b.yaml", "name: b\nspan_days: 30\n");
  write(dir / "job.yaml", job);
  return dir;
}

}  // namespace

TEST(Campaign, ReadsScenariosStagesAndDefaults) {
  auto dir = setup("campaign_ok", "name: quick\nscenarios: [a.yaml, b.yaml]\nstages: [orbit, gfr]\n");
  Campaign c = read_campaign(dir / "job.yaml");
  ASSERT_EQ(c.scenarios.size(), 2u);
  EXPECT_EQ(c.scenarios[1].name, "b");
  EXPECT_TRUE(c.runs("gfr"));
  EXPECT_FALSE(c.runs("lut"));
  EXPECT_EQ(c.gfr_ranks, "all");
  EXPECT_EQ(c.slurm.gfr.ntasks, 2);
}

TEST(Campaign, ErrorsNameTheKeyAndTheProblem) {
  auto dir = setup("campaign_bad", "name: x\nscenarios: [a.yaml, missing.yaml]\n");
  std::string e = error_of(dir / "job.yaml");
  EXPECT_NE(e.find("missing.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("job.yaml:2"), std::string::npos) << e;
  write(dir / "job.yaml", "name: x\nscenarios: [a.yaml]\nstages: [orbit, fly]\n");
  e = error_of(dir / "job.yaml");
  EXPECT_NE(e.find("unknown stage 'fly'"), std::string::npos) << e;
  write(dir / "job.yaml", "name: x\nscenarios: [a.yaml]\nslurm: {gfr: {ntasks: 0}}\n");
  e = error_of(dir / "job.yaml");
  EXPECT_NE(e.find("slurm.gfr.ntasks"), std::string::npos) << e;
  write(dir / "job.yaml", "name: x\nscenarios: [a.yaml]\nscenario: [b.yaml]\n");
  e = error_of(dir / "job.yaml");
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  write(dir / "job.yaml", "name: x\nscenarios: [a.yaml, a.yaml]\n");
  e = error_of(dir / "job.yaml");
  EXPECT_NE(e.find("two scenarios are named 'a'"), std::string::npos) << e;
}

TEST(Campaign, OverridesMergeKeyByKey) {
  auto dir = setup("campaign_merge", "name: q\nscenarios: [a.yaml]\noverrides: {span_days: 3, gfr: {max_degree: 20}}\n");
  Campaign c = read_campaign(dir / "job.yaml");
  config::Node n = c.scenarios[0].config();
  EXPECT_EQ(n.yaml()["span_days"].as<double>(), 3.0);
  EXPECT_EQ(n.yaml()["gfr"]["max_degree"].as<int>(), 20);
  EXPECT_EQ(n.yaml()["gfr"]["sampling_s"].as<int>(), 5) << "untouched keys of a merged section stay";
  EXPECT_EQ(n.yaml()["name"].as<std::string>(), "a");
}

// Guards the variants: each scenario once per variant, in file-then-variant order, named
// <stem>-<variant> (the name inside too), the variant's keys merged after the campaign's
// overrides (and winning), the others untouched; a variant that is not a mapping is refused;
// a campaign whose recovery joins other pairs makes Slurm wait for every prepare task.
TEST(Campaign, VariantsRunEachScenarioOncePerVariant) {
  auto dir = setup("campaign_variants", "name: v\nscenarios: [a.yaml, b.yaml]\noverrides: {span_days: 3, gfr: {max_degree: 20}}\n"
                                        "variants: {low: {}, high: {gfr: {max_degree: 40}}}\n");
  Campaign c = read_campaign(dir / "job.yaml");
  ASSERT_EQ(c.scenarios.size(), 4u);
  EXPECT_EQ(c.scenarios[0].name, "a-low");
  EXPECT_EQ(c.scenarios[1].name, "a-high");
  EXPECT_EQ(c.scenarios[3].name, "b-high");
  EXPECT_EQ(c.scenarios[1].variant, "high");
  EXPECT_EQ(c.scenarios[0].config().yaml()["gfr"]["max_degree"].as<int>(), 20);
  EXPECT_EQ(c.scenarios[1].config().yaml()["gfr"]["max_degree"].as<int>(), 40);
  EXPECT_EQ(c.scenarios[1].config().yaml()["gfr"]["sampling_s"].as<int>(), 5);
  EXPECT_EQ(c.scenarios[1].config().yaml()["span_days"].as<double>(), 3.0);
  EXPECT_EQ(c.scenarios[1].config().yaml()["name"].as<std::string>(), "a-high");
  EXPECT_NE(c.resolved_yaml.find("variants"), std::string::npos);
  write(dir / "job.yaml", "name: v\nscenarios: [a.yaml]\nvariants: {x: 3}\n");
  const std::string e = error_of(dir / "job.yaml");
  EXPECT_NE(e.find("variant 'x': expected a mapping"), std::string::npos) << e;
  write(dir / "p.yaml", "name: p\nspan_days: 30\ngfr: {pairs: [\"b-{variant}\"]}\n");
  write(dir / "job.yaml", "name: v\nscenarios: [p.yaml, b.yaml]\nvariants: {one: {}}\n");
  SlurmScriptOptions o;
  o.run_directory = dir / "run";
  const Campaign paired = read_campaign(dir / "job.yaml");
  bool waits_for_all = false;
  for (const SlurmScript& sc : slurm_scripts(paired, o))
    if (sc.name == "submit.sh") waits_for_all = sc.text.find("--dependency=afterok:$prepare") != std::string::npos;
  EXPECT_TRUE(waits_for_all);
}

TEST(Plan, GroupsTakeWholeScenarios) {
  // 2 ranks, 9 scenarios: two groups of one rank; scenarios alternate.
  Assignment r0 = assign(2, 0, 9), r1 = assign(2, 1, 9);
  EXPECT_EQ(r0.groups, 2);
  EXPECT_EQ(r0.scenarios, (std::vector<std::size_t>{0, 2, 4, 6, 8}));
  EXPECT_EQ(r1.scenarios, (std::vector<std::size_t>{1, 3, 5, 7}));
  // 8 ranks, 3 scenarios: three groups of contiguous ranks (2, 3, 3), each one scenario.
  EXPECT_EQ(assign(8, 1, 3).group, 0);
  EXPECT_EQ(assign(8, 2, 3).group, 1);
  EXPECT_EQ(assign(8, 4, 3).group, 1);
  EXPECT_EQ(assign(8, 5, 3).group, 2);
  EXPECT_EQ(assign(8, 7, 3).scenarios, (std::vector<std::size_t>{2}));
}

TEST(Slurm, ScriptsCarryArrayDependenciesAndResources) {
  auto dir = setup("campaign_slurm",
                   "name: q\nscenarios: [a.yaml, b.yaml]\nslurm: {partition: short, gfr: {ntasks: 4, time: '01:00:00'}}\n");
  Campaign c = read_campaign(dir / "job.yaml");
  auto submit = write_slurm_scripts(c, {dir / "job.yaml", dir / "run", "/opt/graceloop", "srun"}, dir / "slurm");
  std::string prepare = read(dir / "slurm" / "prepare.sbatch"), gfr = read(dir / "slurm" / "gfr.sbatch");
  EXPECT_NE(prepare.find("#SBATCH --array=0-1"), std::string::npos) << prepare;
  EXPECT_NE(prepare.find("--scenario-index \"$SLURM_ARRAY_TASK_ID\" --stages lut,orbit,noise"), std::string::npos);
  EXPECT_NE(prepare.find("#SBATCH --partition=short"), std::string::npos);
  EXPECT_NE(gfr.find("#SBATCH --ntasks=4"), std::string::npos) << gfr;
  EXPECT_NE(gfr.find("#SBATCH --time=01:00:00"), std::string::npos) << gfr;
  EXPECT_NE(gfr.find("srun '/opt/graceloop' run"), std::string::npos) << gfr;
  // sbatch reads #SBATCH directives only up to the first command: none may come after it
  // (an --array after `set -e` once made the array a single job).
  for (const auto& script : {prepare, gfr, read(dir / "slurm" / "report.sbatch")}) {
    std::istringstream lines(script);
    bool command_seen = false;
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("#SBATCH", 0) == 0) {
        EXPECT_FALSE(command_seen) << "directive after a command: " << line << "\n" << script;
      }
      if (!line.empty() && line[0] != '#') command_seen = true;
    }
  }
  std::string s = read(submit);
  // The log files are given on sbatch's command line, shell-quoted (docs/faults.md).
  EXPECT_NE(s.find("logs='" + (dir / "run" / "logs").string() + "'"), std::string::npos) << s;
  EXPECT_NE(s.find("--output=\"$logs/prepare_%A_%a.log\" prepare.sbatch"), std::string::npos) << s;
  EXPECT_NE(s.find("--dependency=aftercorr:$prepare gfr.sbatch"), std::string::npos) << s;
  EXPECT_NE(s.find("--dependency=afterok:$gfr report.sbatch"), std::string::npos) << s;
}

// Issue 22, finding 1: every path reaches a script through shell_quote. Guards that bash
// reads each quoted word of a hostile corpus back as exactly the original text (and runs
// nothing: a payload would print or create a marker), and that control characters, which no
// quoting keeps on one line, are refused naming the option.
TEST(Slurm, ShellQuoteGivesBashTheTextBackForAHostileCorpus) {
  const auto dir = test::temp_dir("shell_quote");
  const std::string marker = (dir / "ran").string();
  const std::vector<std::string> corpus = {
      "plain", "with space", "it's", "'", "''", "\\'\\", "R'; touch " + marker + "; echo '", "$(touch " + marker + ")",
      "`touch " + marker + "`", "\"; touch " + marker + "; \"", "$HOME ${HOME} $((1+1))", "a;b|c&d>e<f", "*?[a-z]~",
      "#SBATCH --wrap=x", "100% %A %j", "-n", "!event", "\xc3\xa9t\xc3\xa9"};
  for (const auto& text : corpus) {
    const std::string script = (dir / "echo.sh").string();
    write(script, "printf '%s' " + shell_quote(text, "--run-dir") + " > " + shell_quote((dir / "out").string(), "out") + "\n");
    ASSERT_EQ(std::system(("bash " + script).c_str()), 0) << text;
    EXPECT_EQ(read(dir / "out"), text);
  }
  EXPECT_FALSE(std::filesystem::exists(marker)) << "a payload ran";
  for (const std::string& bad : std::vector<std::string>{"a\nb", "a\rb", std::string("a\0b", 3), "tab\there", "\x7f"}) {
    try {
      shell_quote(bad, "--run-dir");
      ADD_FAILURE() << "accepted a control character";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--run-dir"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("control character"), std::string::npos) << e.what();
    }
  }
}

// Issue 16, finding 7: RUN/campaign.yaml (the campaign's resolved text) recorded
// `overrides: {}`, losing what was merged into every scenario.
TEST(Campaign, ProvenanceRecordsTheOverrides) {
  auto dir = setup("campaign_provenance", "name: q\nscenarios: [a.yaml]\noverrides: {span_days: 3, gfr: {max_degree: 20}}\n");
  Campaign c = read_campaign(dir / "job.yaml");
  YAML::Node resolved = YAML::Load(c.resolved_yaml);
  EXPECT_EQ(resolved["overrides"]["span_days"].as<double>(), 3.0) << c.resolved_yaml;
  EXPECT_EQ(resolved["overrides"]["gfr"]["max_degree"].as<int>(), 20) << c.resolved_yaml;
}

// Issue 16, findings 7 and 8: a key given twice is an error (it was: first wins in a scenario,
// last wins in the overrides), and stages must come in pipeline order (`[gfr, orbit]` ran).
TEST(Campaign, DuplicateKeysAndStageOrderAreErrors) {
  auto dir = setup("campaign_duplicates", "name: q\nscenarios: [a.yaml]\noverrides: {span_days: 3, span_days: 4}\n");
  std::string e = error_of(dir / "job.yaml");
  EXPECT_NE(e.find("job.yaml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("duplicate key 'span_days'"), std::string::npos) << e;
  write(dir / "job.yaml", "name: q\nscenarios: [a.yaml]\n");
  write(dir / "a.yaml", "name: a\nspan_days: 30\nspan_days: 2\n");
  e = error_of(dir / "job.yaml");
  EXPECT_NE(e.find("a.yaml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("first at line 2"), std::string::npos) << e;
  write(dir / "a.yaml", "name: a\nspan_days: 30\n");
  write(dir / "job.yaml", "name: q\nscenarios: [a.yaml]\nstages: [gfr, orbit]\n");
  e = error_of(dir / "job.yaml");
  EXPECT_NE(e.find("pipeline order"), std::string::npos) << e;
}

// Guards the statement between the lut and the orbit stage (campaign/lut_tables.hpp): what
// the lut stage writes, the orbit stage reads back, satellite by satellite; a broken
// statement names its file and key.
TEST(LutTables, StatementRoundTripsAndNamesItsErrors) {
  const auto dir = test::temp_dir("lut_statement");
  EXPECT_TRUE(read_lut_statement(dir).empty());
  std::filesystem::create_directories(dir / "lut");
  write_lut_statement(dir, {{"A", dir / "shapes/standard.yaml", dir / "lut/standard-0123456789ab.h5", std::string(64, 'a')},
                            {"B", dir / "shapes/other.yaml", dir / "lut/other-ba9876543210.h5", std::string(64, 'b')}});
  const auto tables = read_lut_statement(dir);
  ASSERT_EQ(tables.size(), 2u);
  EXPECT_EQ(tables[0].satellite, "A");
  EXPECT_EQ(tables[1].shape_file, dir / "shapes/other.yaml");
  EXPECT_EQ(tables[1].table, dir / "lut/other-ba9876543210.h5");
  EXPECT_EQ(tables[1].identity, std::string(64, 'b'));
  write(lut_statement_path(dir), "satellites:\n  A: {shape: s.yaml, table: t.h5}\n");
  try {
    read_lut_statement(dir);
    FAIL() << "a statement without identity was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tables.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("identity"), std::string::npos) << e.what();
  }
}
