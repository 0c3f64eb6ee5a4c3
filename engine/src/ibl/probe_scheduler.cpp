#include "prism/ibl/probe_scheduler.hpp"

#include <algorithm>

namespace prism::ibl {

ProbeScheduler::ProbeScheduler(ProbeCycleShape shape) : shape_(shape), costs_(3 + shape.prefilterLevels) {}

uint32_t ProbeScheduler::addProbe(const ProbeSchedule& schedule) {
  Probe probe;
  probe.schedule = schedule;
  probe.schedule.everyFrames = std::max(1u, schedule.everyFrames);
  probe.dueSince = frame_;
  probes_.push_back(probe);
  return uint32_t(probes_.size() - 1);
}

uint32_t ProbeScheduler::addStaticProbe() {
  Probe probe;
  probe.generation = 1;
  probe.due = false;
  probe.fixed = true;
  probes_.push_back(probe);
  return uint32_t(probes_.size() - 1);
}

void ProbeScheduler::markDirty(uint32_t probe) {
  Probe& p = probes_[probe];
  if (p.fixed) return;
  if (p.next > 0 || p.completing) {
    p.again = true;  // after the running cycle; never a restart
  } else if (!p.due) {
    p.due = true;
    p.dueSince = frame_;
  }
}

void ProbeScheduler::updateNow(uint32_t probe) {
  if (probes_[probe].fixed) return;
  markDirty(probe);
  probes_[probe].now = true;
}

std::size_t ProbeScheduler::costSlot(const ProbeWorkItem& item) const {
  switch (item.kind) {
    case ProbeWork::CaptureFace: return 0;
    case ProbeWork::MipChain: return 1;
    case ProbeWork::Irradiance: return 2;
    case ProbeWork::PrefilterLevel: break;
  }
  return 2 + std::clamp<std::size_t>(item.index, 1, shape_.prefilterLevels);
}

void ProbeScheduler::setCost(ProbeWork kind, double milliseconds) {
  ProbeWorkItem item{0, kind, 1};
  const uint32_t items = kind == ProbeWork::PrefilterLevel ? shape_.prefilterLevels : 1;
  for (item.index = 1; item.index <= items; ++item.index) {
    Cost& cost = costs_[costSlot(item)];
    if (cost.samples.empty()) cost.milliseconds = milliseconds;
  }
}

void ProbeScheduler::measured(const ProbeWorkItem& item, double milliseconds) {
  Cost& cost = costs_[costSlot(item)];
  if (cost.samples.size() == kCostSamples) cost.samples.erase(cost.samples.begin());
  cost.samples.push_back(milliseconds);
  std::vector<double> sorted = cost.samples;
  std::sort(sorted.begin(), sorted.end());
  const size_t middle = sorted.size() / 2;
  cost.milliseconds = sorted.size() % 2 ? sorted[middle] : 0.5 * (sorted[middle - 1] + sorted[middle]);
}

ProbeState ProbeScheduler::state(uint32_t probe) const {
  const Probe& p = probes_[probe];
  if (p.next > 0 || p.completing) return ProbeState::Updating;
  if (p.generation == 0) return ProbeState::Stale;
  return p.due ? ProbeState::Waiting : ProbeState::Live;
}

ProbeWorkItem ProbeScheduler::item(uint32_t probe, uint32_t step) const {
  ProbeWorkItem item;
  item.probe = probe;
  item.slot = 1 - probes_[probe].live;
  item.startsCycle = step == 0;
  item.completesCycle = step + 1 == shape_.items();
  if (step < shape_.faces) {
    item.kind = ProbeWork::CaptureFace;
    item.index = step;
  } else if (step == shape_.faces) {
    item.kind = ProbeWork::MipChain;
  } else if (step <= shape_.faces + shape_.prefilterLevels) {
    item.kind = ProbeWork::PrefilterLevel;
    item.index = step - shape_.faces;
  } else {
    item.kind = ProbeWork::Irradiance;
  }
  return item;
}

void ProbeScheduler::settle(uint64_t frame) {
  frame_ = frame;
  for (Probe& p : probes_) {
    if (p.completing) {  // its last item ran with the previous frame: the new version goes live
      p.completing = false;
      p.next = 0;
      p.live = 1 - p.live;
      ++p.generation;
      if (p.again) {
        p.again = false;
        p.due = true;
        p.dueSince = frame;
      }
    }
    const uint64_t nextStart = p.cycleStart + p.schedule.everyFrames;
    if (p.schedule.update == ProbeUpdate::EveryNFrames && p.started && !p.due && p.next == 0 &&
        frame >= nextStart) {
      p.due = true;
      p.dueSince = nextStart;
    }
  }
}

std::vector<ProbeWorkItem> ProbeScheduler::plan(uint64_t frame, double budgetMs) {
  settle(frame);
  std::vector<uint32_t> order;
  for (uint32_t i = 0; i < probes_.size(); ++i) {
    const Probe& p = probes_[i];
    if (!p.completing && (p.next > 0 || p.due)) order.push_back(i);
  }
  const auto urgency = [&](uint32_t i) {
    const Probe& p = probes_[i];
    return double(p.schedule.priority) * double(1 + frame - std::min(frame, p.dueSince));
  };
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    const bool nowA = probes_[a].now, nowB = probes_[b].now;
    return nowA != nowB ? nowA : urgency(a) > urgency(b);
  });

  std::vector<ProbeWorkItem> items;
  double planned = 0.0;
  const auto take = [&](uint32_t i) {
    Probe& p = probes_[i];
    const ProbeWorkItem next = item(i, p.next);
    if (next.startsCycle) {
      p.due = false;
      p.started = true;
      p.cycleStart = frame;
      p.snapshot = frame;
    }
    planned += cost(next);
    items.push_back(next);
    if (++p.next == shape_.items()) p.completing = true;
  };
  // Once a more urgent probe's next item does not fit, the rest of the budget goes only to
  // cycles already under way: starting new ones there would spread the budget over many
  // half-done cycles and delay every one of them.
  bool blocked = false;
  for (const uint32_t i : order) {
    Probe& p = probes_[i];
    if (p.now) {  // the whole cycle, budget or not
      while (!p.completing) take(i);
      p.now = false;
      continue;
    }
    if (blocked && p.next == 0) continue;
    while (!p.completing && planned + cost(item(i, p.next)) <= budgetMs) take(i);
    if (!p.completing) blocked = true;
  }
  if (items.empty() && !order.empty()) take(order.front());  // one item over the budget
  return items;
}

}  // namespace prism::ibl
