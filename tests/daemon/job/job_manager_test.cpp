// JobManager with fake parts: the order of the lines, the look-ahead bound,
// printing before slicing ends, pause within one line, cancel and failures
// recorded in the state directory.
#include "daemon/job/job_manager.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <future>
#include <thread>

#include <asio/io_context.hpp>

#include "support/fake_job_parts.hpp"

namespace lamina {
namespace {

using namespace std::chrono_literals;
using testing::FakeChannel;
using testing::FakeLayerSource;
using testing::FakePlanner;

class JobManagerTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() /
               ("lamina-job-test-" + std::to_string(::getpid()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
        store_ = std::make_unique<JobRecordStore>(dir_.string());
    }
    void TearDown() override {
        manager_.reset();
        std::filesystem::remove_all(dir_);
    }

    JobManager& make_manager(int lookahead) {
        JobManager::Observers observers;
        observers.changed = [this](const JobRecord& r) {
            if (r.layer_printing >= 0)
                max_ahead_ = std::max(max_ahead_, static_cast<long long>(r.layers_sliced) - 1 - r.layer_printing);
            if (r.state == JobState::printing && sliced_when_first_printing_ < 0)
                sliced_when_first_printing_ = static_cast<long long>(r.layers_sliced);
        };
        observers.sliced = [this](std::size_t index, const Layer&) {
            if (manager_ && manager_->record().layer_printing >= 0)
                max_ahead_ = std::max(max_ahead_, static_cast<long long>(index) - manager_->record().layer_printing);
        };
        manager_ = std::make_unique<JobManager>(io_, channel_, *store_, lookahead, observers);
        channel_.on_ack = [this] { manager_->on_line_acknowledged(); };
        return *manager_;
    }

    JobSpec spec(std::size_t layers, int ahead, int lines_per_layer, int fail_at = -1) {
        JobSpec s;
        s.file = "cube.json";
        s.profile = "generic-i3";
        s.prepare = ready_job(std::make_unique<FakeLayerSource>(layers, fail_at),
                              std::make_unique<FakePlanner>(ahead, lines_per_layer));
        return s;
    }

    // A job whose model "loads" until the test opens the gate (a big STEP file).
    JobSpec slow_loading_spec(std::shared_future<void> gate, std::size_t layers, int ahead) {
        JobSpec s = spec(layers, ahead, 3);
        s.prepare = [gate, ready = s.prepare](std::stop_token stop) {
            gate.wait();
            return ready(stop);
        };
        return s;
    }

    // Runs the loop, acknowledging one line at a time (a printer executing),
    // until `done` or the time runs out.
    bool print_until(const std::function<bool()>& done, std::chrono::milliseconds limit = 5000ms) {
        auto end = std::chrono::steady_clock::now() + limit;
        while (std::chrono::steady_clock::now() < end) {
            io_.restart();
            io_.poll();
            if (done()) return true;
            if (!channel_.acknowledge()) std::this_thread::sleep_for(1ms);
        }
        return false;
    }
    void settle() {
        for (int i = 0; i < 50; ++i) {
            io_.restart();
            io_.poll();
            std::this_thread::sleep_for(1ms);
        }
    }

    std::filesystem::path dir_;
    asio::io_context io_;
    FakeChannel channel_{3};
    std::unique_ptr<JobRecordStore> store_;
    std::unique_ptr<JobManager> manager_;
    long long max_ahead_ = 0;
    long long sliced_when_first_printing_ = -1;
};

TEST_F(JobManagerTest, AFullJobSendsEveryLineOnceInOrderWithoutCommentsAndEndsDone) {
    auto& m = make_manager(4);
    m.start(spec(30, 2, 5));
    ASSERT_TRUE(print_until([&] { return m.state() == JobState::done; }));
    EXPECT_EQ(channel_.sent, FakePlanner::expected_program(30, 5));
    EXPECT_EQ(m.record().lines_sent, static_cast<long long>(channel_.sent.size()));
    EXPECT_EQ(m.record().lines_acknowledged, m.record().lines_sent);
    EXPECT_EQ(m.record().layers_sliced, 30u);
    EXPECT_EQ(store_->load()->state, JobState::done);
}

TEST_F(JobManagerTest, TheWorkerStaysWithinTheLookaheadBudgetOfThePrintedLayer) {
    auto& m = make_manager(5);
    m.start(spec(80, 2, 4));
    ASSERT_TRUE(print_until([&] { return m.state() == JobState::done; }));
    EXPECT_GT(max_ahead_, 0);
    // The highest sliced layer index minus the index of the layer being sent.
    EXPECT_LE(max_ahead_, 5) << "the worker ran further ahead than the look-ahead budget";
    EXPECT_GE(max_ahead_, 4) << "the budget should be used (the queue was kept full)";
}

TEST_F(JobManagerTest, TheEffectiveLookaheadIsTheConfiguredDepthOrThePlannersHoldPlusTwo) {
    // Configured 2, but the planner holds 4 layers for the skins: the worker
    // needs 4 + 1 (its own) + 1 (the queue) = 6.
    auto& m = make_manager(2);
    m.start(spec(60, 4, 4));
    ASSERT_TRUE(print_until([&] { return m.state() == JobState::done; }));
    EXPECT_EQ(m.effective_lookahead(), 6);
    EXPECT_EQ(m.configured_lookahead(), 2);
    EXPECT_LE(max_ahead_, 6) << "the worker ran further ahead than the effective depth";
    EXPECT_GE(max_ahead_, 5) << "the effective depth should be used";
}

TEST_F(JobManagerTest, AJobLoadsItsModelOnTheWorkerWhileTheLoopKeepsRunning) {
    auto& m = make_manager(4);
    std::promise<void> open_gate;
    m.start(slow_loading_spec(open_gate.get_future().share(), 25, 1));
    settle();  // the loop runs freely meanwhile
    EXPECT_EQ(m.state(), JobState::slicing);
    EXPECT_TRUE(m.loading());
    EXPECT_EQ(m.record().total_layers, 0u) << "the layer count is known only once the model is loaded";
    EXPECT_TRUE(channel_.sent.empty());
    open_gate.set_value();
    ASSERT_TRUE(print_until([&] { return m.state() == JobState::done; }));
    EXPECT_FALSE(m.loading());
    EXPECT_EQ(m.record().total_layers, 25u);
    EXPECT_EQ(channel_.sent, FakePlanner::expected_program(25, 3));
}

TEST_F(JobManagerTest, AModelThatCannotBeLoadedFailsTheJobWithTheLoadersMessage) {
    auto& m = make_manager(4);
    JobSpec s = spec(10, 1, 1);
    s.prepare = [](std::stop_token) -> PreparedJob {
        throw InputError("broken.json: bodies[0].faces: expected an array");
    };
    m.start(std::move(s));
    ASSERT_TRUE(print_until([&] { return m.state() == JobState::failed; }));
    EXPECT_EQ(m.record().last_error, "broken.json: bodies[0].faces: expected an array");
    EXPECT_FALSE(m.loading());
    EXPECT_EQ(store_->load()->last_error, "broken.json: bodies[0].faces: expected an array");
}

TEST_F(JobManagerTest, CancelDuringALongModelLoadAnswersWithoutWaitingForTheLoad) {
    auto& m = make_manager(4);
    std::promise<void> open_gate;
    m.start(slow_loading_spec(open_gate.get_future().share(), 25, 1));
    settle();
    bool cancelled = false;
    m.cancel("cancelled by the user", [&](std::optional<std::string> error) { cancelled = !error; });
    ASSERT_TRUE(print_until([&] { return cancelled; }, 2000ms)) << "cancel waited for the model load";
    EXPECT_EQ(m.state(), JobState::cancelled);
    EXPECT_EQ(channel_.sent, cancel_script(m.head_position(), m.park())) << "no job line was sent";
    open_gate.set_value();  // the retired worker finishes loading, sees the stop and leaves
    settle();
    EXPECT_EQ(m.state(), JobState::cancelled);
    EXPECT_EQ(channel_.sent, cancel_script(m.head_position(), m.park()));
}

TEST_F(JobManagerTest, PrintingStartsLongBeforeSlicingEnds) {
    auto& m = make_manager(4);
    m.start(spec(200, 1, 3));
    ASSERT_TRUE(print_until([&] { return m.state() == JobState::done; }));
    ASSERT_GE(sliced_when_first_printing_, 0);
    EXPECT_LT(sliced_when_first_printing_, 10);
}

TEST_F(JobManagerTest, PauseStopsFeedingAtOnceThenParksAndResumeContinues) {
    auto& m = make_manager(4);
    m.start(spec(20, 1, 10));
    ASSERT_TRUE(print_until([&] { return m.record().layer_printing >= 3; }));
    bool paused = false;
    m.pause([&](std::optional<std::string> error) { paused = !error; });
    std::size_t sent_at_pause = channel_.sent.size();
    EXPECT_EQ(m.state(), JobState::paused);
    ASSERT_TRUE(print_until([&] { return paused; }));
    // Only the pause script followed the pause: no job line.
    std::vector<std::string> after(channel_.sent.begin() + static_cast<long>(sent_at_pause), channel_.sent.end());
    EXPECT_EQ(after, pause_script(m.head_position(), m.park()));
    settle();
    EXPECT_EQ(channel_.sent.size(), sent_at_pause + after.size()) << "nothing is fed while paused";
    bool resumed = false;
    m.resume([&](std::optional<std::string> error) { resumed = !error; });
    ASSERT_TRUE(print_until([&] { return m.state() == JobState::done; }));
    EXPECT_TRUE(resumed);
    // With the scripts removed, the program is exactly the planner's.
    std::vector<std::string> program = channel_.sent;
    auto pause_at = program.begin() + static_cast<long>(sent_at_pause);
    program.erase(pause_at, pause_at + static_cast<long>(after.size() + resume_script(m.head_position(), m.park()).size()));
    EXPECT_EQ(program, FakePlanner::expected_program(20, 10));
}

TEST_F(JobManagerTest, CancelRunsTheCancelScriptWithHeatersOffAndIsRecorded) {
    auto& m = make_manager(4);
    m.start(spec(50, 1, 10));
    ASSERT_TRUE(print_until([&] { return m.record().layer_printing >= 2; }));
    bool cancelled = false;
    m.cancel("cancelled by the user", [&](std::optional<std::string> error) { cancelled = !error; });
    ASSERT_TRUE(print_until([&] { return cancelled; }));
    EXPECT_EQ(m.state(), JobState::cancelled);
    const auto cancel = cancel_script(m.head_position(), m.park());
    ASSERT_GE(channel_.sent.size(), cancel.size());
    EXPECT_TRUE(std::equal(cancel.begin(), cancel.end(), channel_.sent.end() - static_cast<long>(cancel.size())));
    EXPECT_NE(std::find(cancel.begin(), cancel.end(), "M104 S0"), cancel.end());
    auto saved = store_->load();
    ASSERT_TRUE(saved);
    EXPECT_EQ(saved->state, JobState::cancelled);
    EXPECT_EQ(saved->last_error, "cancelled by the user");
}

TEST_F(JobManagerTest, AModelErrorMidwayFailsTheJobNamingTheLayerAndStopsTheHeaters) {
    auto& m = make_manager(4);
    m.start(spec(40, 1, 4, 12));
    ASSERT_TRUE(print_until([&] { return m.state() == JobState::failed; }));
    EXPECT_NE(m.record().last_error.find("layer 12"), std::string::npos) << m.record().last_error;
    EXPECT_NE(m.record().last_error.find("degenerate surface"), std::string::npos);
    const auto safe = safe_stop_script();
    EXPECT_TRUE(std::equal(safe.begin(), safe.end(), channel_.sent.end() - static_cast<long>(safe.size())));
    EXPECT_EQ(store_->load()->state, JobState::failed);
}

TEST_F(JobManagerTest, APrinterFailureIsRecordedWithTheLayerAndLineReached) {
    auto& m = make_manager(4);
    m.start(spec(40, 1, 4));
    ASSERT_TRUE(print_until([&] { return m.record().layer_printing >= 5; }));
    m.fail("printer reset");
    auto saved = store_->load();
    ASSERT_TRUE(saved);
    EXPECT_EQ(saved->state, JobState::failed);
    EXPECT_EQ(saved->last_error, "printer reset");
    EXPECT_GE(saved->layer_printing, 5);
    EXPECT_GT(saved->lines_acknowledged, 0);
}

TEST_F(JobManagerTest, ARecordLeftRunningByADeadDaemonIsShownAsInterrupted) {
    JobRecord running;
    running.id = 7;
    running.file = "sphere.json";
    running.state = JobState::printing;
    running.layer_printing = 33;
    running.lines_acknowledged = 4096;
    store_->save(running);
    auto& m = make_manager(4);
    EXPECT_EQ(m.record().id, 7);
    EXPECT_EQ(m.record().state, JobState::failed);
    EXPECT_NE(m.record().last_error.find("interrupted"), std::string::npos);
    EXPECT_NE(m.record().last_error.find("layer 33"), std::string::npos);
    EXPECT_EQ(store_->load()->state, JobState::failed);
    // The next job gets the next id.
    EXPECT_EQ(m.start(spec(3, 0, 1)), 8);
}

TEST_F(JobManagerTest, RequestsTheStateDoesNotAllowAreRefusedWithAReason) {
    auto& m = make_manager(4);
    try {
        m.pause([](auto) {});
        FAIL() << "pause while idle must be refused";
    } catch (const JobStateError& e) {
        EXPECT_STREQ(e.what(), "cannot pause: not printing");
    }
    EXPECT_THROW(m.resume([](auto) {}), JobStateError);
    EXPECT_THROW(m.cancel("x", [](auto) {}), JobStateError);
    channel_.ready_ = false;
    EXPECT_THROW(m.start(spec(3, 0, 1)), JobStateError);
    channel_.ready_ = true;
    m.start(spec(30, 1, 1));
    EXPECT_THROW(m.start(spec(3, 0, 1)), JobStateError);
}

}  // namespace
}  // namespace lamina
