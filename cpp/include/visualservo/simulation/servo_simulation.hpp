#pragma once
/// The closed servo loop in simulation: sensing, features, control law, robot, history.

#include <atomic>
#include <memory>
#include <thread>
#include <utility>
#include <vector>

#include "visualservo/camera/pixel_noise.hpp"
#include "visualservo/servo/measurement.hpp"
#include "visualservo/servo/servo.hpp"
#include "visualservo/simulation/simulation_options.hpp"
#include "visualservo/simulation/simulation_result.hpp"
#include "visualservo/simulation/simulation_setup.hpp"

namespace visualservo {

/// A servo run stepped from Python or C++.
///
/// One servo run, stepped by step() or run to its end by run(). Each control step k:
///  1. the true points are projected (a point behind the camera or outside the image ends the
///     run with kLeftFieldOfView); at the 2D rate the pixels are measured (noise, then
///     quantization), at the 3D rate the 3D data is refreshed (true, or estimated by POSIT /
///     stereo from the noisy pixels); with delay the previous sample is used;
///  2. the true pose error is checked against the tolerances (kConverged);
///  3. the Servo of the task (servo/servo.hpp: the same object a real loop uses, built from
///     the controller's models) turns the measurement into the twist v = -lambda L^+ e (a
///     singular L ends the run with kSingular);
///  4. the sample is recorded, then the twist is held over dt: exactly for a free-flying
///     camera (wTc <- wTc exp(dt v)); for a robot, v goes to the end effector through the
///     controller's eTc, to joint velocities through the damped inverse Jacobian, and the
///     joints are integrated (a limit ends the run with kJointLimit);
///  5. divergence (camera too far from the target) and the time limit end the run.
/// Numerical trouble ends the run with kDiverged and leaves no non-finite value in the result:
/// a measurement that noise or quantization made non-finite (the true pixels are recorded),
/// a non-finite L or twist (Servo status non_finite), a step whose pose overflows (the last
/// finite state is kept).
/// Per step there is no heap allocation once the first step has sized the workspaces (with
/// ThreeDSource::kTrue or POSIT; the stereo rigid fit allocates small temporaries), except
/// that the history, reserved for 4096 samples, grows (doubling) in longer runs.
///
/// Threads: one simulation is stepped by one thread at a time. step() and run() take the
/// object for their duration and raise an error (RuntimeError in Python) when another thread
/// runs it, instead of two loops writing the same history; reading its results while another
/// thread runs it raises the same error. Distinct simulations run in parallel freely.
///
/// C++: the object is taken by a Claim; a second thread gets std::logic_error, and the readers
/// are safe only while claimed_elsewhere() is false.
class ServoSimulation {
 public:
  /// Exclusive use of the simulation by the calling thread until destroyed. Reentrant on the
  /// thread that holds it (run() inside a Claim, step() inside run()); std::logic_error naming
  /// the object when another thread holds it. A caller that gives up a lock before it runs the
  /// simulation (the Python binding, which releases the GIL) takes the Claim first.
  class Claim {
   public:
    explicit Claim(ServoSimulation& simulation);
    ~Claim();
    Claim(const Claim&) = delete;
    Claim& operator=(const Claim&) = delete;

   private:
    ServoSimulation& simulation_;
    bool owner_ = false;
  };

  /// Validates the setup and options (std::invalid_argument naming the field) and prepares the
  /// desired features from the desired pose.
  ServoSimulation(const SimulationSetup& setup, const SimulationOptions& options);
  ~ServoSimulation();
  ServoSimulation(const ServoSimulation&) = delete;
  ServoSimulation& operator=(const ServoSimulation&) = delete;

  /// One control step; returns the status (kRunning while the run goes on).
  SimulationStatus step();
  /// Steps until the run ends; computes the metrics.
  const SimulationResult& run();

  SimulationStatus status() const { return result_.status; }
  /// Simulated time (s) of the next sample.
  double time() const { return time_; }
  /// True current poses.
  const Pose& cTo() const { return cTo_; }
  const Pose& wTc() const { return wTc_; }
  /// The last commanded twist of the controlled frame (zero before the first step).
  const Twist& twist() const { return twist_; }
  /// The measurement used by the last step.
  const Measurement& measurement() const { return *used_; }
  /// The servo task that computes the twists.
  const Servo& servo() const { return servo_; }
  /// The result so far (metrics are filled when the run ends).
  const SimulationResult& result() const { return result_; }
  /// The result moved out, without copying its history (what simulate() returns); the
  /// simulation is left with an empty one: call it once, after the run.
  SimulationResult take_result() { return std::move(result_); }
  /// The options of the run (the servo's among them).
  const SimulationOptions& options() const { return options_; }
  /// True while a thread other than the caller holds a Claim (runs step() or run()).
  bool claimed_elsewhere() const {
    const std::thread::id owner = owner_.load(std::memory_order_acquire);
    return owner != std::thread::id() && owner != std::this_thread::get_id();
  }

 private:
  SimulationStatus advance();

  bool sense();
  bool measure_3d(Measurement& m);
  void record(const Twist& twist);
  void apply(const Twist& twist);
  Eigen::Vector3d moving_position() const;
  void finish(SimulationStatus status);

  SimulationSetup setup_;
  SimulationOptions options_;
  std::unique_ptr<Robot> robot_;
  Servo servo_;
  PixelNoise noise_;

  Pose wTo_, wTc_, cTo_, wTe_, moving_start_, moving_goal_;
  bool eye_to_hand_ = false;
  bool joint_space_ = false;
  Matrix6d eVc_;  // eJe of a free-flying camera in joint space: qdot is the camera twist
  Twist twist_ = Twist::Zero();
  double time_ = 0.0;
  long step_index_ = 0;
  long max_steps_ = 0;
  int period_2d_ = 1, period_3d_ = 1;
  double reference_distance_ = 0.0;
  SimulationStatus pending_ = SimulationStatus::kRunning;
  bool in_view_ = true;  // every point in front and in the image at the last sense()
  Points3 points_c_;
  Points2 true_pixels_, true_right_;
  Measurement current_, previous_;
  const Measurement* used_ = &current_;
  Points2 start_pixels_, goal_pixels_;
  SimulationResult result_;
  std::atomic<std::thread::id> owner_{std::thread::id()};
};

/// Runs one task to its end (ServoSimulation(setup, options).run()).
SimulationResult simulate(const SimulationSetup& setup, const SimulationOptions& options);

/// The most threads simulate_many and SimulationBatch accept: more cost a stack each and gain
/// nothing on any machine (the batch never starts more threads than it has tasks).
constexpr int kMaxSimulationThreads = 4096;

/// Runs many tasks on `threads` threads (0: hardware concurrency, at most 4096, and never more
/// than the tasks); result i belongs to task i
/// whatever the number of threads. setups and options must have the same size, or options one
/// element shared by all. Each task is validated by its run, on the worker threads; after a
/// failure no later task starts, and the exception of the lowest failed task index is rethrown
/// once all threads stop (bad input: the error a validation in task order gives).
std::vector<SimulationResult> simulate_many(const std::vector<SimulationSetup>& setups,
                                            const std::vector<SimulationOptions>& options,
                                            int threads = 0);

/// simulate_many with the tasks given one at a time while the first ones already run: the
/// thread that made the batch adds the tasks in order (add) while `threads` - 1 worker threads
/// (`threads` 0: hardware concurrency) run those added so far; finish() makes the calling
/// thread the last worker and returns once every task has run. A caller
/// that converts each task from other objects (the Python binding) then does that serial work
/// while the runs go on, instead of before them. The results and the exception rethrown are
/// those of simulate_many on the same tasks (result i belongs to task i whatever the threads).
/// With one thread no worker is started: finish() runs the tasks on the calling thread.
class SimulationBatch {
 public:
  /// Room for `count` tasks; std::invalid_argument naming "threads" if threads < 0 or
  /// threads > 4096 (kMaxSimulationThreads).
  SimulationBatch(std::size_t count, int threads = 0);
  /// Without finish(): stops the workers (a task that runs finishes first) and drops the results.
  ~SimulationBatch();
  SimulationBatch(const SimulationBatch&) = delete;
  SimulationBatch& operator=(const SimulationBatch&) = delete;

  /// Adds the next task (index: the number added before); std::invalid_argument once `count`
  /// tasks were added.
  void add(SimulationSetup setup, const SimulationOptions& options);
  /// Waits for every task and returns the results, or rethrows the exception of the lowest
  /// failed task index (after a failure no later task starts). std::invalid_argument if fewer
  /// than `count` tasks were added. Call once.
  std::vector<SimulationResult> finish();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace visualservo
