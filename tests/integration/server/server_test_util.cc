#include "server_test_util.h"

#include <arpa/inet.h>
#include <dirent.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRep_Builder.hxx>
#include <Bnd_Box.hxx>
#include <TopoDS_Compound.hxx>
#include <gp_Ax1.hxx>
#include <gp_Dir.hxx>
#include <gp_Pln.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>

#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_split.h"
#include "absl/time/clock.h"
#include "core/step_loader.h"
#include "grpc/reflection/v1alpha/reflection.grpc.pb.h"

extern char** environ;

namespace shellseg::testing {
namespace {

std::string ServerBinary() {
  if (const char* env = std::getenv("SHELLSEG_SERVER")) return env;
  return SHELLSEG_SERVER_BINARY;
}

}  // namespace

std::string ReadSourceFile(std::string_view relative_path) {
  const std::string path = std::string(SHELLSEG_SOURCE_DIR) + "/" + std::string(relative_path);
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "cannot read %s\n", path.c_str());
    std::abort();
  }
  std::ostringstream contents;
  contents << in.rdbuf();
  return contents.str();
}

const std::string& ManySolidsStep(int copies) {
  static std::mutex mu;
  static std::map<int, std::string> cache;
  std::lock_guard<std::mutex> lock(mu);
  std::string& cached = cache[copies];
  if (!cached.empty()) return cached;
  absl::StatusOr<LoadedStep> loaded = LoadStep(ReadSourceFile(kTwoSolidPart));
  if (!loaded.ok()) {
    std::fprintf(stderr, "cannot load %s: %s\n", kTwoSolidPart,
                 std::string(loaded.status().message()).c_str());
    std::abort();
  }
  Bnd_Box box;
  for (const Part& part : loaded->parts) BRepBndLib::Add(part.shape, box);
  const double step_x = 1.5 * std::sqrt(box.SquareExtent());
  BRep_Builder builder;
  TopoDS_Compound compound;
  builder.MakeCompound(compound);
  for (int i = 0; i < copies; ++i) {
    gp_Trsf shift;
    shift.SetTranslation(gp_Vec(step_x * i, 0, 0));
    // Deep copies: copies sharing one TShape (Moved) would share its tessellation
    // too, and every copy after the first would cost next to nothing.
    for (const Part& part : loaded->parts) {
      builder.Add(compound, BRepBuilderAPI_Transform(part.shape, shift, /*theCopy=*/true).Shape());
    }
  }
  absl::StatusOr<std::string> step = WriteStep(compound);
  if (!step.ok()) {
    std::fprintf(stderr, "cannot write the many-solids part: %s\n",
                 std::string(step.status().message()).c_str());
    std::abort();
  }
  cached = std::move(*step);
  return cached;
}

std::string TurnedStep(std::string_view relative_path, const Vec3& axis, double degrees) {
  const std::string path(relative_path);
  absl::StatusOr<LoadedStep> loaded = LoadStep(ReadSourceFile(path));
  if (!loaded.ok()) {
    std::fprintf(stderr, "cannot load %s: %s\n", path.c_str(),
                 std::string(loaded.status().message()).c_str());
    std::abort();
  }
  gp_Trsf turn;
  turn.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(axis.x, axis.y, axis.z)),
                   degrees * M_PI / 180.0);
  BRep_Builder builder;
  TopoDS_Compound compound;
  builder.MakeCompound(compound);
  for (const Part& part : loaded->parts) {
    builder.Add(compound, BRepBuilderAPI_Transform(part.shape, turn, /*theCopy=*/true).Shape());
  }
  absl::StatusOr<std::string> step = WriteStep(compound);
  if (!step.ok()) {
    std::fprintf(stderr, "cannot write the turned part: %s\n",
                 std::string(step.status().message()).c_str());
    std::abort();
  }
  return *step;
}

std::string FaceOnlyStep() {
  const TopoDS_Face face = BRepBuilderAPI_MakeFace(gp_Pln(), 0, 10, 0, 10).Face();
  absl::StatusOr<std::string> step = WriteStep(face);
  if (!step.ok()) std::abort();
  return *step;
}

TestServer::TestServer(std::vector<std::string> extra_args, std::vector<std::string> extra_env,
                       std::string tls_root_pem)
    : tls_root_pem_(std::move(tls_root_pem)) {
  std::vector<std::string> args = {ServerBinary(), "--listen=127.0.0.1:0",
                                   "--metrics_listen=127.0.0.1:0"};
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // The environment is built before fork: the child may only exec.
  std::vector<char*> envp;
  for (char** e = environ; *e != nullptr; ++e) envp.push_back(*e);
  for (std::string& e : extra_env) envp.push_back(e.data());
  envp.push_back(nullptr);

  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) return;
  pid_ = fork();
  if (pid_ == 0) {
    // Child: only async-signal-safe calls until exec.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    dup2(pipe_fds[1], STDERR_FILENO);
    const int devnull = open("/dev/null", O_WRONLY);
    dup2(devnull, STDOUT_FILENO);
    execve(argv[0], argv.data(), envp.data());
    _exit(127);
  }
  close(pipe_fds[1]);
  if (pid_ < 0) {
    close(pipe_fds[0]);
    return;
  }
  log_reader_ = std::thread([this, fd = pipe_fds[0]] { ReadLog(fd); });
  const absl::Time deadline = absl::Now() + absl::Seconds(60);
  while (absl::Now() < deadline && running()) {
    for (const nlohmann::json& e : Events("serving")) {
      grpc_port_ = e.value("grpc_port", 0);
      metrics_port_ = e.value("metrics_port", 0);
    }
    if (grpc_port_ > 0) break;
    absl::SleepFor(absl::Milliseconds(10));
  }
  if (grpc_port_ == 0) {
    std::fprintf(stderr, "shellseg-server did not start; its log:\n");
    for (const std::string& line : LogLines()) std::fprintf(stderr, "%s\n", line.c_str());
    return;
  }
  // Serving once the workers are up too, so tests measure jobs, not start-up.
  const absl::Time workers_deadline = absl::Now() + absl::Seconds(30);
  while (absl::Now() < workers_deadline && WorkerPids().empty()) {
    absl::SleepFor(absl::Milliseconds(10));
  }
}

TestServer::~TestServer() {
  if (pid_ > 0 && running()) {
    kill(pid_, SIGKILL);
    WaitForExit(absl::Seconds(10));
  }
  if (log_reader_.joinable()) log_reader_.join();
}

void TestServer::ReadLog(int fd) {
  std::string pending;
  char buffer[4096];
  while (true) {
    const ssize_t n = read(fd, buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    pending.append(buffer, static_cast<size_t>(n));
    size_t newline;
    while ((newline = pending.find('\n')) != std::string::npos) {
      std::lock_guard<std::mutex> lock(mu_);
      log_lines_.push_back(pending.substr(0, newline));
      pending.erase(0, newline + 1);
    }
  }
  close(fd);
}

std::shared_ptr<grpc::Channel> TestServer::NewChannel() const {
  grpc::ChannelArguments arguments;
  arguments.SetMaxReceiveMessageSize(256 << 20);
  if (!tls_root_pem_.empty()) {
    grpc::SslCredentialsOptions tls;
    tls.pem_root_certs = tls_root_pem_;
    return grpc::CreateCustomChannel(address(), grpc::SslCredentials(tls), arguments);
  }
  return grpc::CreateCustomChannel(address(), grpc::InsecureChannelCredentials(), arguments);
}

std::unique_ptr<v1::ShellSegService::Stub> TestServer::NewStub() const {
  return v1::ShellSegService::NewStub(NewChannel());
}

void TestServer::Signal(int signal_number) const {
  if (pid_ > 0) kill(pid_, signal_number);
}

bool TestServer::running() {
  if (pid_ <= 0 || exit_status_) return false;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_) {
    exit_status_ = status;
    return false;
  }
  return true;
}

std::optional<int> TestServer::WaitForExit(absl::Duration timeout) {
  const absl::Time deadline = absl::Now() + timeout;
  while (running()) {
    if (absl::Now() >= deadline) return std::nullopt;
    absl::SleepFor(absl::Milliseconds(5));
  }
  return exit_status_;
}

std::vector<std::string> TestServer::LogLines() const {
  std::lock_guard<std::mutex> lock(mu_);
  return log_lines_;
}

std::vector<nlohmann::json> TestServer::Events(std::string_view event) const {
  std::vector<nlohmann::json> events;
  for (const std::string& line : LogLines()) {
    nlohmann::json parsed = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (parsed.is_object() && parsed.value("event", "") == event) events.push_back(parsed);
  }
  return events;
}

bool TestServer::WaitForEvent(std::string_view event,
                              const std::function<bool(const nlohmann::json&)>& match,
                              absl::Duration timeout) const {
  const absl::Time deadline = absl::Now() + timeout;
  do {
    for (const nlohmann::json& e : Events(event)) {
      if (match(e)) return true;
    }
    absl::SleepFor(absl::Milliseconds(10));
  } while (absl::Now() < deadline);
  return false;
}

std::vector<pid_t> TestServer::WorkerPids() const {
  std::vector<pid_t> children;
  DIR* proc = opendir("/proc");
  if (proc == nullptr) return children;
  while (dirent* entry = readdir(proc)) {
    pid_t pid = 0;
    if (!absl::SimpleAtoi(entry->d_name, &pid)) continue;
    std::ifstream stat("/proc/" + std::string(entry->d_name) + "/stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    // "pid (comm) state ppid ...": comm may hold spaces, so parse after the last ')'.
    const size_t paren = line.rfind(')');
    if (paren == std::string::npos) continue;
    std::istringstream rest(line.substr(paren + 1));
    std::string state;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid == pid_ && state != "Z") children.push_back(pid);
  }
  closedir(proc);
  return children;
}

bool TestServer::WaitForWorkers(size_t count, const std::vector<pid_t>& exclude,
                                absl::Duration timeout) const {
  const absl::Time deadline = absl::Now() + timeout;
  do {
    std::vector<pid_t> pids = WorkerPids();
    bool fresh = pids.size() == count;
    for (pid_t pid : pids) {
      if (std::find(exclude.begin(), exclude.end(), pid) != exclude.end()) fresh = false;
    }
    if (fresh) return true;
    absl::SleepFor(absl::Milliseconds(10));
  } while (absl::Now() < deadline);
  return false;
}

std::string TestServer::ScrapeMetrics() const {
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return {};
  timeval timeout = {5, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof(timeout));
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(metrics_port_));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::string response;
  if (connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0) {
    const std::string request = "GET /metrics HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n";
    if (send(fd, request.data(), request.size(), MSG_NOSIGNAL) ==
        static_cast<ssize_t>(request.size())) {
      char buffer[8192];
      ssize_t n;
      while ((n = recv(fd, buffer, sizeof(buffer), 0)) > 0) response.append(buffer, n);
    }
  }
  close(fd);
  const size_t body = response.find("\r\n\r\n");
  return body == std::string::npos ? std::string() : response.substr(body + 4);
}

std::optional<double> TestServer::Metric(std::string_view sample) const {
  const std::string metrics = ScrapeMetrics();
  const absl::string_view name(sample.data(), sample.size());
  for (absl::string_view line : absl::StrSplit(metrics, '\n')) {
    if (absl::StartsWith(line, name) && line.size() > name.size() && line[name.size()] == ' ') {
      double value = 0;
      if (absl::SimpleAtod(line.substr(name.size() + 1), &value)) return value;
    }
  }
  return std::nullopt;
}

bool TestServer::WaitForMetric(std::string_view sample, double value,
                               absl::Duration timeout) const {
  const absl::Time deadline = absl::Now() + timeout;
  do {
    if (Metric(sample) == value) return true;
    absl::SleepFor(absl::Milliseconds(20));
  } while (absl::Now() < deadline);
  return false;
}

std::vector<v1::SolidSummary> CallResult::Summaries() const {
  std::vector<v1::SolidSummary> summaries;
  for (const v1::RecognizeResponse& r : responses) {
    if (r.has_summary()) summaries.push_back(r.summary());
  }
  return summaries;
}

std::map<int, std::vector<v1::FaceResult>> CallResult::FacesBySolid() const {
  std::map<int, std::vector<v1::FaceResult>> faces;
  for (const v1::RecognizeResponse& r : responses) {
    if (!r.has_faces()) continue;
    std::vector<v1::FaceResult>& solid = faces[r.faces().solid_index()];
    solid.insert(solid.end(), r.faces().faces().begin(), r.faces().faces().end());
  }
  return faces;
}

int CallResult::ProgressCount() const {
  int count = 0;
  for (const v1::RecognizeResponse& r : responses) count += r.has_progress() ? 1 : 0;
  return count;
}

CallResult Recognize(v1::ShellSegService::Stub& stub, const CallSpec& spec) {
  CallResult result;
  grpc::ClientContext context;
  context.set_deadline(absl::ToChronoTime(absl::Now() + spec.deadline));
  const absl::Time start = absl::Now();
  auto stream = stub.Recognize(&context);
  bool writable = true;
  if (spec.send_options) {
    v1::RecognizeRequest request;
    *request.mutable_options() = spec.options;
    writable = stream->Write(request);
  }
  const size_t chunk = std::max<size_t>(spec.chunk_size, 1);
  for (size_t offset = 0; writable && offset < spec.step.size(); offset += chunk) {
    v1::RecognizeRequest request;
    request.set_chunk(spec.step.substr(offset, chunk));
    // A false Write means the server already ended the call (an early error).
    writable = stream->Write(request);
  }
  if (writable) stream->WritesDone();
  v1::RecognizeResponse response;
  std::optional<absl::Time> cancelled_at;
  while (stream->Read(&response)) {
    result.responses.push_back(response);
    if (!cancelled_at && spec.on_response && !spec.on_response(response)) {
      cancelled_at = absl::Now();
      context.TryCancel();
    }
  }
  result.status = stream->Finish();
  result.elapsed = absl::Now() - start;
  if (cancelled_at) result.cancel_to_status = absl::Now() - *cancelled_at;
  return result;
}

OpenCall::OpenCall(v1::ShellSegService::Stub& stub, const v1::RecognizeOptions& options) {
  context_.set_deadline(absl::ToChronoTime(absl::Now() + absl::Seconds(120)));
  stream_ = stub.Recognize(&context_);
  v1::RecognizeRequest request;
  *request.mutable_options() = options;
  stream_->Write(request);
}

OpenCall::~OpenCall() {
  if (!finished_) {
    context_.TryCancel();
    stream_->Finish();
  }
}

CallResult OpenCall::Complete(const std::string& step) {
  CallResult result;
  const absl::Time start = absl::Now();
  for (size_t offset = 0; offset < step.size(); offset += 64 << 10) {
    v1::RecognizeRequest request;
    request.set_chunk(step.substr(offset, 64 << 10));
    if (!stream_->Write(request)) break;
  }
  stream_->WritesDone();
  v1::RecognizeResponse response;
  while (stream_->Read(&response)) result.responses.push_back(response);
  result.status = stream_->Finish();
  result.elapsed = absl::Now() - start;
  finished_ = true;
  return result;
}

std::optional<grpc::health::v1::HealthCheckResponse::ServingStatus> CheckHealth(
    const std::shared_ptr<grpc::Channel>& channel, const std::string& service) {
  auto stub = grpc::health::v1::Health::NewStub(channel);
  grpc::ClientContext context;
  context.set_deadline(absl::ToChronoTime(absl::Now() + absl::Seconds(5)));
  grpc::health::v1::HealthCheckRequest request;
  request.set_service(service);
  grpc::health::v1::HealthCheckResponse response;
  if (!stub->Check(&context, request, &response).ok()) return std::nullopt;
  return response.status();
}

std::vector<std::string> ListServicesByReflection(const std::shared_ptr<grpc::Channel>& channel) {
  auto stub = grpc::reflection::v1alpha::ServerReflection::NewStub(channel);
  grpc::ClientContext context;
  context.set_deadline(absl::ToChronoTime(absl::Now() + absl::Seconds(5)));
  auto stream = stub->ServerReflectionInfo(&context);
  grpc::reflection::v1alpha::ServerReflectionRequest request;
  request.set_list_services("");
  std::vector<std::string> names;
  if (stream->Write(request)) {
    stream->WritesDone();
    grpc::reflection::v1alpha::ServerReflectionResponse response;
    while (stream->Read(&response)) {
      for (const auto& service : response.list_services_response().service()) {
        names.push_back(service.name());
      }
    }
  }
  stream->Finish();
  return names;
}

}  // namespace shellseg::testing
