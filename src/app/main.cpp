// slosh6: closed-loop flight software / 6DOF / slosh simulation.
//
//   slosh6 run DECK [--set key.path=value]... [--output DIR]
//   slosh6 check DECK [--set key.path=value]...
//   slosh6 tank TANKDECK [--set key.path=value]... [--output DIR] [--restart]   (mpirun: N ranks)
//   slosh6 keys
//   slosh6 --help | --version
//
// Exit status: 0 done, 1 internal or system failure, 2 bad input (deck or command
// line), 3 the run diverged or ran a tank dry, 128+N stopped by signal N (history kept).
#include <mpi.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "Petsc.hpp"
#include "Simulation.hpp"
#include "TankRun.hpp"
#include "core/Errors.hpp"
#include "input/Deck.hpp"

#ifndef SLOSH6_VERSION
#define SLOSH6_VERSION "unknown"
#endif

namespace {

using namespace slosh6;

std::atomic<bool> stopRequested{false};
std::atomic<int> stopSignal{0};

extern "C" void onSignal(int sig) {
  stopSignal.store(sig);
  stopRequested.store(true);
}

/// MPI_Init / MPI_Finalize around the whole program.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv) { MPI_Init(&argc, &argv); }
  ~MpiSession() { MPI_Finalize(); }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  [[nodiscard]] static int rank() {
    int r = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &r);
    return r;
  }
};

const char* usage =
    "usage: slosh6 run DECK [--set key.path=value]... [--output DIR]\n"
    "       slosh6 check DECK [--set key.path=value]...\n"
    "       slosh6 tank TANKDECK [--set key.path=value]... [--output DIR] [--restart]\n"
    "       slosh6 keys\n"
    "       slosh6 --help | --version\n"
    "\n"
    "  run     simulate the deck closed loop; writes DIR/history.h5 (default DIR:\n"
    "          out/<deck name>), progress on stderr\n"
    "  check   validate the deck and print its derived quantities (masses, centres of\n"
    "          mass, inertias, liquid heights, analog parameters and their formulas,\n"
    "          thruster sets, time steps)\n"
    "  tank    run one tank's CFD under the deck's prescribed motion (mpirun -np N: N\n"
    "          ranks); writes DIR/tank.h5 and field snapshots with DIR/fields.xdmf\n"
    "          and DIR/checkpoint.h5 (every checkpoint_interval of wall time, on a stop\n"
    "          signal and at the end); --restart continues from it to the deck's end_time\n"
    "  keys    print the deck reference (every key, type, unit, default) as Markdown\n"
    "  --set   override a deck key before validation, e.g. --set simulation.end_time=60,\n"
    "          --set tanks.fuel.fill.fraction=0.3, --set 'tanks.*.model={type: frozen}'\n"
    "\n"
    "exit status: 0 done, 1 failure, 2 bad input, 3 diverged, 128+N stopped by signal N\n";

struct Arguments {
  std::string command;
  std::string deck;
  std::vector<std::string> overrides;
  std::string output;
  bool restart = false;
};

Arguments parse(int argc, char** argv) {
  Arguments a;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) throw InputError("no command given\n" + std::string(usage));
  a.command = args[0];
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& s = args[i];
    const auto value = [&](const char* flag) {
      if (i + 1 >= args.size()) throw InputError(std::string(flag) + " needs a value");
      return args[++i];
    };
    if (s == "--set") {
      a.overrides.push_back(value("--set"));
    } else if (s.rfind("--set=", 0) == 0) {
      a.overrides.push_back(s.substr(6));
    } else if (s == "--output" || s == "-o") {
      a.output = value("--output");
    } else if (s == "--restart") {
      a.restart = true;
    } else if (!s.empty() && s[0] == '-') {
      throw InputError("unknown option '" + s + "'\n" + std::string(usage));
    } else if (a.deck.empty()) {
      a.deck = s;
    } else {
      throw InputError("unexpected argument '" + s + "'");
    }
  }
  const bool needsDeck = a.command == "run" || a.command == "check" || a.command == "tank";
  if (needsDeck && a.deck.empty()) throw InputError(a.command + ": no deck given\n" + usage);
  if (!needsDeck && a.command != "keys") {
    throw InputError("unknown command '" + a.command + "'\n" + std::string(usage));
  }
  if (a.restart && a.command != "tank") {
    throw InputError("--restart: only slosh6 tank restarts (from DIR/checkpoint.h5)");
  }
  if (a.output.empty() && !a.deck.empty()) {
    a.output = (std::filesystem::path("out") / std::filesystem::path(a.deck).stem()).string();
  }
  return a;
}

int run(const Arguments& a) {
  const Deck deck = loadDeck(a.deck, a.overrides);
  Simulation sim(deck);
  std::signal(SIGTERM, onSignal);
  std::signal(SIGINT, onSignal);
  RunOptions options;
  options.outputDirectory = a.output;
  options.stopRequested = &stopRequested;
  options.log = &std::cerr;
  options.progressInPlace = isatty(STDERR_FILENO) != 0;
  std::cerr << "slosh6 " << SLOSH6_VERSION << ": " << a.deck << " (" << sim.label() << ") -> "
            << a.output << "/history.h5\n";
  const RunSummary s = sim.run(options);
  const double simulated = s.endTime - deck.startTime;
  std::cerr << "done: " << s.steps << " steps, " << simulated << " s simulated in " << s.wallSeconds
            << " s wall (" << (s.wallSeconds > 0 ? simulated / s.wallSeconds : 0)
            << " x real time); history: " << s.historyPath << "\n";
  if (s.stoppedBySignal) {
    std::cerr << "stopped by signal " << stopSignal.load() << " at t = " << s.endTime
              << " s; history kept\n";
    return 128 + stopSignal.load();
  }
  return exit_status::ok;
}

int tank(const Arguments& a) {
  const TankRunDeck deck = loadTankDeck(a.deck, a.overrides);
  std::signal(SIGTERM, onSignal);
  std::signal(SIGINT, onSignal);
  TankRunOptions options;
  options.outputDirectory = a.output;
  options.stopRequested = &stopRequested;
  options.log = &std::cerr;
  options.progressInPlace = isatty(STDERR_FILENO) != 0;
  options.restart = a.restart;
  const TankRunSummary s = runTank(deck, MPI_COMM_WORLD, options);
  if (MpiSession::rank() == 0) {
    std::cerr << "done: " << s.steps << " fluid steps to t = " << s.endTime << " s in "
              << s.wallSeconds << " s wall; " << s.cellStepsPerSecondPerCore
              << " cell-steps/s/core; " << s.meanPoissonIterations
              << " pressure iterations per step (residual x " << s.poissonContraction
              << " per iteration); history: " << a.output << "/tank.h5\n";
    const SolverStatistics& st = s.statistics;
    const double perStep = 1e3 / static_cast<double>(std::max(s.steps, 1L));
    std::cerr << "ms per step: advection " << st.secondsAdvection * perStep << ", curvature "
              << st.secondsCurvature * perStep << ", momentum " << st.secondsMomentum * perStep
              << ", pressure " << st.secondsPressure * perStep << ", integrals "
              << st.secondsIntegrals * perStep << ", output " << s.outputSeconds * perStep << "\n";
  }
  if (s.stoppedBySignal) return 128 + stopSignal.load();
  return exit_status::ok;
}

int dispatch(const Arguments& a) {
  if (a.command == "keys") {
    std::cout << deckReference();
    return exit_status::ok;
  }
  if (a.command == "tank") return tank(a);
  if (a.command == "check") {
    const Deck deck = loadDeck(a.deck, a.overrides);
    Simulation(deck).describe(std::cout);
    return exit_status::ok;
  }
  return run(a);
}

}  // namespace

int main(int argc, char** argv) {
  MpiSession mpi(argc, argv);
  if (argc >= 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    if (MpiSession::rank() == 0) std::cout << usage;
    return exit_status::ok;
  }
  if (argc >= 2 && std::string(argv[1]) == "--version") {
    if (MpiSession::rank() == 0) std::cout << "slosh6 " << SLOSH6_VERSION << "\n";
    return exit_status::ok;
  }
  PetscSession petsc(&argc, &argv);
  const bool tankCommand = argc >= 2 && std::string(argv[1]) == "tank";
  // `tank` decomposes over all ranks; otherwise rank 0 does everything until the CFD tank
  // groups exist, and the others wait.
  if (!tankCommand && MpiSession::rank() != 0) return exit_status::ok;
  try {
    return dispatch(parse(argc, argv));
  } catch (const InputError& e) {
    // Every rank reads the same deck and fails alike: rank 0 speaks for them.
    if (MpiSession::rank() == 0) std::cerr << "error: " << e.what() << "\n";
    return exit_status::badInput;
  } catch (const DivergenceError& e) {
    if (MpiSession::rank() == 0) std::cerr << "\nerror: " << e.what() << "\n";
    return exit_status::diverged;
  } catch (const std::exception& e) {
    std::cerr << "error (rank " << MpiSession::rank() << "): " << e.what() << "\n";
    int size = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    // A failure on one rank would leave the others waiting in a collective call.
    if (size > 1) MPI_Abort(MPI_COMM_WORLD, exit_status::failure);
    return exit_status::failure;
  }
}
