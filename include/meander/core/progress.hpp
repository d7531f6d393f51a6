#pragma once
// A progress bar on stderr for long runs, drawn only when stderr is a terminal (so logs and CI
// output stay clean). Redraws at most ten times a second.

#include <chrono>
#include <string>

namespace meander {

class ProgressBar {
 public:
  ProgressBar(std::string label, double total);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // done in the units of total; extra: a short status text shown after the bar.
  void Update(double done, const std::string& extra = "");
  void Finish();
  static bool Enabled();

 private:
  std::string label_;
  double total_;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace meander
