// AXI4-Lite master model with random wait states, and a checker of the AXI4-Lite rules on the
// slave's outputs, for a Verilated top with flat s_axil_* ports (csgm_axi_top).  Runs as an agent
// of csgm::rtl::Driver: drive() before the edge, sample() just before it.  read()/write() are
// blocking: they tick the driver until the response has been taken.
//
// Wait states: before raising AWVALID, WVALID (independently, so the data can come first) and
// ARVALID, and before raising BREADY/RREADY, the master waits a random number of cycles
// (each cycle with probability `wait`).
//
// Rules checked every cycle (AMBA AXI4-Lite, IHI 0022): a VALID of the slave, once high, stays
// high until its handshake, with its payload (BRESP, RDATA, RRESP) unchanged; BVALID only for
// a write whose address and data were both taken; RVALID only for a taken read address; the
// master's own VALIDs and payloads obey the same rule (by construction, checked anyway).
#pragma once

#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "rtl_driver.hpp"

namespace csgm::rtl {

template <class Top>
class AxilMaster {
 public:
  AxilMaster(Driver<Top>& drv, uint64_t seed, double wait) : drv_(drv), rng_(seed), wait_(wait) {
    drv_.on_drive([this] { drive(); });
    drv_.on_sample([this] { sample(); });
    drv_->s_axil_awvalid = 0;
    drv_->s_axil_wvalid = 0;
    drv_->s_axil_arvalid = 0;
    drv_->s_axil_bready = 0;
    drv_->s_axil_rready = 0;
    drv_->s_axil_awprot = 0;
    drv_->s_axil_arprot = 0;
  }

  /// Write; returns BRESP (0 OKAY, 2 SLVERR).
  int write(uint32_t addr, uint32_t data, uint32_t strb = 0xF) {
    op_ = Op::Write;
    addr_ = addr;
    data_ = data;
    strb_ = strb;
    aw_done_ = w_done_ = resp_done_ = false;
    aw_wait_ = draw();
    w_wait_ = draw();
    resp_wait_ = draw();
    run();
    ++writes;
    return resp_;
  }
  /// Read; returns RDATA, RRESP in *resp.
  uint32_t read(uint32_t addr, int* resp = nullptr) {
    op_ = Op::Read;
    addr_ = addr;
    aw_done_ = resp_done_ = false;
    aw_wait_ = draw();
    resp_wait_ = draw();
    run();
    ++reads;
    if (resp) *resp = resp_;
    return rdata_;
  }

  void set_wait(double w) { wait_ = w; }
  bool ok() const { return violations.empty(); }
  std::string first_violation() const { return violations.empty() ? "" : violations.front(); }

  std::vector<std::string> violations;
  uint64_t reads = 0, writes = 0, timeouts = 0;
  uint64_t max_latency = 0;  // longest transaction, cycles from its start to its response

 private:
  enum class Op { Idle, Write, Read };

  int draw() {
    int n = 0;
    while (wait_ > 0 && n < 16 && std::uniform_real_distribution<double>(0, 1)(rng_) < wait_) ++n;
    return n;
  }
  void run() {
    const uint64_t t0 = drv_.cycles();
    if (!drv_.run_until([&] { return resp_done_; }, 10000)) {
      ++timeouts;
      violation("no response within 10000 cycles");
    }
    max_latency = std::max<uint64_t>(max_latency, drv_.cycles() - t0);
    op_ = Op::Idle;
    drv_->s_axil_awvalid = 0;
    drv_->s_axil_wvalid = 0;
    drv_->s_axil_arvalid = 0;
    drv_->s_axil_bready = 0;
    drv_->s_axil_rready = 0;
  }
  void drive() {
    auto& t = drv_.top();
    t.s_axil_awvalid = t.s_axil_wvalid = t.s_axil_arvalid = 0;
    t.s_axil_bready = t.s_axil_rready = 0;
    if (op_ == Op::Write) {
      if (!aw_done_) {
        if (aw_wait_ > 0) --aw_wait_;
        else {
          t.s_axil_awvalid = 1;
          t.s_axil_awaddr = addr_;
        }
      }
      if (!w_done_) {
        if (w_wait_ > 0) --w_wait_;
        else {
          t.s_axil_wvalid = 1;
          t.s_axil_wdata = data_;
          t.s_axil_wstrb = strb_;
        }
      }
      if (resp_wait_ > 0) --resp_wait_;
      else t.s_axil_bready = 1;
    } else if (op_ == Op::Read) {
      if (!aw_done_) {
        if (aw_wait_ > 0) --aw_wait_;
        else {
          t.s_axil_arvalid = 1;
          t.s_axil_araddr = addr_;
        }
      }
      if (resp_wait_ > 0) --resp_wait_;
      else t.s_axil_rready = 1;
    }
  }
  void sample() {
    auto& t = drv_.top();
    // ---- the rules, on every cycle ----
    if (prev_bvalid_ && !prev_bready_) {
      if (!t.s_axil_bvalid) violation("BVALID dropped before BREADY");
      else if (t.s_axil_bresp != prev_bresp_) violation("BRESP changed while BVALID and not BREADY");
    }
    if (prev_rvalid_ && !prev_rready_) {
      if (!t.s_axil_rvalid) violation("RVALID dropped before RREADY");
      else if (t.s_axil_rdata != prev_rdata_ || t.s_axil_rresp != prev_rresp_)
        violation("RDATA/RRESP changed while RVALID and not RREADY");
    }
    if (prev_awvalid_ && !prev_awready_ && (!t.s_axil_awvalid || t.s_axil_awaddr != prev_awaddr_))
      violation("master: AWVALID/AWADDR changed before AWREADY");
    if (prev_wvalid_ && !prev_wready_ && (!t.s_axil_wvalid || t.s_axil_wdata != prev_wdata_))
      violation("master: WVALID/WDATA changed before WREADY");
    if (prev_arvalid_ && !prev_arready_ && (!t.s_axil_arvalid || t.s_axil_araddr != prev_araddr_))
      violation("master: ARVALID/ARADDR changed before ARREADY");
    if (t.s_axil_bvalid && std::min(aw_taken_, w_taken_) <= b_taken_)
      violation("BVALID without a write whose address and data were taken");
    if (t.s_axil_rvalid && ar_taken_ <= r_taken_) violation("RVALID without a taken read address");
    if (t.s_axil_bresp != 0 && t.s_axil_bresp != 2 && t.s_axil_bvalid) violation("BRESP neither OKAY nor SLVERR");
    if (t.s_axil_rresp != 0 && t.s_axil_rresp != 2 && t.s_axil_rvalid) violation("RRESP neither OKAY nor SLVERR");
    // ---- handshakes ----
    if (t.s_axil_awvalid && t.s_axil_awready) {
      ++aw_taken_;
      if (op_ == Op::Write) aw_done_ = true;
    }
    if (t.s_axil_wvalid && t.s_axil_wready) {
      ++w_taken_;
      if (op_ == Op::Write) w_done_ = true;
    }
    if (t.s_axil_arvalid && t.s_axil_arready) {
      ++ar_taken_;
      if (op_ == Op::Read) aw_done_ = true;
    }
    if (t.s_axil_bvalid && t.s_axil_bready) {
      ++b_taken_;
      resp_ = t.s_axil_bresp;
      resp_done_ = true;
    }
    if (t.s_axil_rvalid && t.s_axil_rready) {
      ++r_taken_;
      resp_ = t.s_axil_rresp;
      rdata_ = t.s_axil_rdata;
      resp_done_ = true;
    }
    prev_bvalid_ = t.s_axil_bvalid;
    prev_bready_ = t.s_axil_bready;
    prev_bresp_ = t.s_axil_bresp;
    prev_rvalid_ = t.s_axil_rvalid;
    prev_rready_ = t.s_axil_rready;
    prev_rdata_ = t.s_axil_rdata;
    prev_rresp_ = t.s_axil_rresp;
    prev_awvalid_ = t.s_axil_awvalid;
    prev_awready_ = t.s_axil_awready;
    prev_awaddr_ = t.s_axil_awaddr;
    prev_wvalid_ = t.s_axil_wvalid;
    prev_wready_ = t.s_axil_wready;
    prev_wdata_ = t.s_axil_wdata;
    prev_arvalid_ = t.s_axil_arvalid;
    prev_arready_ = t.s_axil_arready;
    prev_araddr_ = t.s_axil_araddr;
  }
  void violation(const std::string& what) {
    std::ostringstream s;
    s << "cycle " << drv_.cycles() << ": " << what;
    if (violations.size() < 20) violations.push_back(s.str());
  }

  Driver<Top>& drv_;
  std::mt19937_64 rng_;
  double wait_;
  Op op_ = Op::Idle;
  uint32_t addr_ = 0, data_ = 0, strb_ = 0xF, rdata_ = 0;
  int resp_ = 0;
  int aw_wait_ = 0, w_wait_ = 0, resp_wait_ = 0;
  bool aw_done_ = false, w_done_ = false, resp_done_ = false;
  uint64_t aw_taken_ = 0, w_taken_ = 0, ar_taken_ = 0, b_taken_ = 0, r_taken_ = 0;
  bool prev_bvalid_ = false, prev_bready_ = false, prev_rvalid_ = false, prev_rready_ = false;
  bool prev_awvalid_ = false, prev_awready_ = false, prev_wvalid_ = false, prev_wready_ = false;
  bool prev_arvalid_ = false, prev_arready_ = false;
  uint32_t prev_bresp_ = 0, prev_rdata_ = 0, prev_rresp_ = 0, prev_awaddr_ = 0, prev_wdata_ = 0, prev_araddr_ = 0;
};

}  // namespace csgm::rtl
