// Sweeps (Sweep.h): results independent of the thread count, a throwing
// case recorded and counted, shards merged back to the unsharded results,
// the merge's refusals, shards from the command line and a Slurm array's
// environment, result files read back exactly. Shards in separate processes
// and on a local Slurm cluster: tests/sweep/check_shards.sh,
// tests/slurm/check_slurm.sh.
#include "SweepDemo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace flexbeam;
using test::sameRecords;

namespace {

std::string tempDir(const std::string& name) {
    const auto d = std::filesystem::temp_directory_path() /
                   ("flexbeam_sweep_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d.string();
}

template <class F> std::string errorOf(F&& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

SweepOptions quiet(unsigned threads, SweepShard shard = {}) {
    SweepOptions o;
    o.threads = threads;
    o.quiet = true;
    o.shard = shard;
    return o;
}

} // namespace

TEST(Sweep, ResultsAreInCaseOrderAndIndependentOfTheThreadCount) {
    const Sweep sweep("demo", test::demoCases(9));
    const SweepResults one = sweep.run(test::runDemoCase, quiet(1));
    ASSERT_EQ(one.records.size(), 9u);
    for (int i = 0; i < 9; ++i) {
        EXPECT_EQ(one.records[i].index, i);
        EXPECT_EQ(one.records[i].input.name, sweep.cases()[i].name);
        EXPECT_EQ(one.records[i].status, SweepRecord::Status::Completed);
        ASSERT_EQ(one.records[i].values.size(), 3u);
        EXPECT_GT(std::abs(one.records[i].values[0].second), 1e-5); // the tip moves
    }
    // Different cases give different results (the test can see a mix-up).
    EXPECT_NE(one.records[0].values[0].second, one.records[1].values[0].second);
    for (unsigned threads : {2u, 4u}) {
        std::string why;
        EXPECT_TRUE(sameRecords(sweep.run(test::runDemoCase, quiet(threads)), one, &why))
            << threads << " threads: " << why;
    }
}

TEST(Sweep, ACaseThatThrowsIsRecordedAndCountedAndTheOthersComplete) {
    const Sweep sweep("demo", test::demoCases(6, true));
    std::ostringstream log;
    SweepOptions o = quiet(2);
    o.quiet = false;
    o.progress = &log;
    o.progressInterval = 0;
    const SweepResults r = sweep.run(test::runDemoCase, o);
    EXPECT_EQ(r.failed(), 1);
    EXPECT_EQ(r.completed(), 5);
    const SweepRecord& bad = r.records[3];
    EXPECT_EQ(bad.input.name, "bad_section");
    EXPECT_EQ(bad.status, SweepRecord::Status::Failed);
    EXPECT_NE(bad.message.find("bendingStiffness"), std::string::npos) << bad.message;
    EXPECT_TRUE(bad.values.empty());
    // Progress: one line per case here, the last says all are done.
    EXPECT_NE(log.str().find("sweep demo: 6/6 cases done, 1 failed"), std::string::npos)
        << log.str();
    EXPECT_NE(log.str().find("s left"), std::string::npos) << log.str();
    // A case the function reports as diverged.
    const SweepResults d = sweep.run(
        [](const SweepCase& c) {
            SweepOutput out;
            out.diverged = c.name == "case01_TLM";
            out.message = out.diverged ? "diverged at t = 1 s" : "";
            return out;
        },
        quiet(1));
    EXPECT_EQ(d.diverged(), 1);
    EXPECT_EQ(d.records[1].status, SweepRecord::Status::Diverged);
    EXPECT_EQ(d.records[1].message, "diverged at t = 1 s");
}

TEST(Sweep, ShardsMergeToTheUnshardedResultsBitForBit) {
    const Sweep sweep("demo", test::demoCases(11, true));
    const SweepResults all = sweep.run(test::runDemoCase, quiet(2));
    const std::string dir = tempDir("merge");
    for (int N : {1, 3, 7}) {
        std::vector<std::string> files;
        int held = 0;
        for (int i = 0; i < N; ++i) {
            const SweepResults part = sweep.run(test::runDemoCase, quiet(1, {i, N}));
            held += int(part.records.size());
            for (const SweepRecord& rec : part.records)
                EXPECT_EQ(rec.index % N, i);
            files.push_back(dir + "/shard" + std::to_string(i) + "of" + std::to_string(N) +
                            ".json");
            part.writeJson(files.back());
        }
        EXPECT_EQ(held, 11);
        const SweepResults merged = Sweep::merge(files);
        std::string why;
        EXPECT_TRUE(sameRecords(merged, all, &why)) << N << ": " << why;
        EXPECT_EQ(merged.mergedShards, N);
        EXPECT_EQ(merged.failed(), 1);
    }
    std::filesystem::remove_all(dir);
}

TEST(Sweep, MergeRefusesMissingAndDuplicatedShardsOtherSweepsAndOtherPrograms) {
    const Sweep sweep("demo", test::demoCases(5));
    const std::string dir = tempDir("refuse");
    std::vector<std::string> f;
    for (int i = 0; i < 3; ++i) {
        f.push_back(dir + "/s" + std::to_string(i) + ".json");
        sweep.run(test::runDemoCase, quiet(1, {i, 3})).writeJson(f.back());
    }
    EXPECT_NO_THROW(Sweep::merge(f));
    std::string e = errorOf([&] { Sweep::merge({f[0], f[2]}); });
    EXPECT_NE(e.find("shard 1/3 is missing"), std::string::npos) << e;
    e = errorOf([&] { Sweep::merge({f[0], f[1], f[2], f[1]}); });
    EXPECT_NE(e.find("shard 1/3 is given twice"), std::string::npos) << e;
    // Shards of another sweep: other cases.
    const Sweep other("demo", test::demoCases(5, false, 0.04));
    const std::string g = dir + "/other.json";
    other.run(test::runDemoCase, quiet(1, {1, 3})).writeJson(g);
    e = errorOf([&] { Sweep::merge({f[0], g, f[2]}); });
    EXPECT_NE(e.find("is a shard of another sweep"), std::string::npos) << e;
    // A shard computed by another program (its digest changed in the file).
    SweepResults p = SweepResults::readJson(f[1]);
    p.programDigest ^= 0x1234;
    const std::string h = dir + "/otherprogram.json";
    p.writeJson(h);
    e = errorOf([&] { Sweep::merge({f[0], h, f[2]}); });
    EXPECT_NE(e.find("was computed by another program"), std::string::npos) << e;
    // A case given twice: a shard file that also holds another shard's case.
    SweepResults q = SweepResults::readJson(f[0]);
    q.records.push_back(SweepResults::readJson(f[1]).records[0]);
    const std::string k = dir + "/twice.json";
    q.writeJson(k);
    e = errorOf([&] { Sweep::merge({k, f[1], f[2]}); });
    EXPECT_NE(e.find("which belongs to shard 1/3"), std::string::npos) << e;
    // A shard count that differs.
    const std::string l = dir + "/half.json";
    sweep.run(test::runDemoCase, quiet(1, {0, 2})).writeJson(l);
    e = errorOf([&] { Sweep::merge({f[0], f[1], l}); });
    EXPECT_NE(e.find("shards of a different count"), std::string::npos) << e;
    // A file that is not a results file.
    std::ofstream(dir + "/junk.json") << "{\"sweep\": 3";
    e = errorOf([&] { Sweep::merge({dir + "/junk.json"}); });
    EXPECT_NE(e.find("not a results file"), std::string::npos) << e;
    std::filesystem::remove_all(dir);
}

TEST(Sweep, ShardsComeFromTheCommandLineOrASlurmArraysEnvironment) {
    EXPECT_EQ(SweepShard::parse("2/7").index, 2);
    EXPECT_EQ(SweepShard::parse("2/7").count, 7);
    for (const char* bad : {"7/7", "-1/3", "1", "a/3", "1/0", "1/3x"})
        EXPECT_NE(errorOf([&] { SweepShard::parse(bad); }).find("must be i/N"), std::string::npos)
            << bad;
    const char* argv[] = {"prog", "--shard", "1/4"};
    EXPECT_EQ(SweepShard::fromCommandLine(3, argv).text(), "1/4");
    const char* argv2[] = {"prog", "--shard=3/5"};
    EXPECT_EQ(SweepShard::fromCommandLine(2, argv2).text(), "3/5");
    for (const char* v : {"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_COUNT", "SLURM_ARRAY_TASK_MIN",
                          "SLURM_ARRAY_TASK_MAX", "SLURM_ARRAY_TASK_STEP"})
        ::unsetenv(v);
    EXPECT_EQ(SweepShard::fromEnvironment().text(), "0/1");
    ::setenv("SLURM_ARRAY_TASK_ID", "2", 1);
    ::setenv("SLURM_ARRAY_TASK_COUNT", "5", 1);
    EXPECT_EQ(SweepShard::fromEnvironment().text(), "2/5");
    ::unsetenv("SLURM_ARRAY_TASK_COUNT");
    ::setenv("SLURM_ARRAY_TASK_MIN", "1", 1);
    ::setenv("SLURM_ARRAY_TASK_MAX", "4", 1);
    EXPECT_EQ(SweepShard::fromEnvironment().text(), "1/4"); // --array=1-4: task 2 is shard 1
    ::setenv("SLURM_ARRAY_TASK_STEP", "2", 1);
    EXPECT_NE(errorOf([] { SweepShard::fromEnvironment(); }).find("without steps"),
              std::string::npos);
    ::unsetenv("SLURM_ARRAY_TASK_STEP");
    ::unsetenv("SLURM_ARRAY_TASK_MIN");
    ::unsetenv("SLURM_ARRAY_TASK_MAX");
    EXPECT_NE(errorOf([] { SweepShard::fromEnvironment(); }).find("cannot tell the shard count"),
              std::string::npos);
    ::unsetenv("SLURM_ARRAY_TASK_ID");
}

TEST(Sweep, ResultFilesAreReadBackExactly) {
    Sweep sweep("files", {{"a \"quoted\", name", {{"x", "1.5"}, {"label", "tab\there"}}},
                          {"b", {{"x", "2"}}}});
    const SweepResults r = sweep.run(
        [](const SweepCase& c) {
            SweepOutput o;
            o.values = {{"third", 1.0 / 3.0}, {"tiny", 4.9e-324}, {"x", c.number("x")},
                        {"nan", NAN}, {"inf", -INFINITY}};
            return o;
        },
        quiet(1));
    const std::string dir = tempDir("files");
    r.writeJson(dir + "/r.json");
    r.writeCsv(dir + "/r.csv");
    const SweepResults back = SweepResults::readJson(dir + "/r.json");
    EXPECT_EQ(back.sweep, "files");
    EXPECT_EQ(back.caseDigest, sweep.caseDigest());
    EXPECT_EQ(back.programDigest, programDigest());
    EXPECT_NE(programDigest(), 0u);
    std::string why;
    EXPECT_TRUE(sameRecords(back, r, &why)) << why;
    std::ifstream csv(dir + "/r.csv");
    std::string header;
    std::getline(csv, header);
    EXPECT_EQ(header, "index,name,status,wall_s,x,label,third,tiny,x,nan,inf,message");
    std::filesystem::remove_all(dir);
    // Case names must be unique and inputs present.
    EXPECT_NE(errorOf([] { Sweep("s", {{"a", {}}, {"a", {}}}); }).find("given twice"),
              std::string::npos);
    EXPECT_NE(errorOf([] { SweepCase{"c", {}}.number("x"); }).find("has no input 'x'"),
              std::string::npos);
    EXPECT_NE(errorOf([] { SweepCase{"c", {{"x", "1.5m"}}}.number("x"); })
                  .find("is not a number"),
              std::string::npos);
    // The digest sees every input.
    EXPECT_NE(Sweep("s", {{"a", {{"x", "1"}}}}).caseDigest(),
              Sweep("s", {{"a", {{"x", "2"}}}}).caseDigest());
}
