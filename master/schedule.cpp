#include "master/schedule.hpp"

#include <algorithm>

namespace springbok::master {

Schedule::Schedule(std::vector<int> ranks, int in_flight, int max_attempts)
    : ranks_(std::move(ranks)),
      in_flight_(std::max(1, in_flight)),
      max_attempts_(std::max(1, std::min<int>(max_attempts, static_cast<int>(ranks_.size())))),
      outstanding_(ranks_.size(), 0) {}

void Schedule::begin(std::size_t count, std::span<const std::size_t> order) {
  if (!settled()) throw std::logic_error("Schedule::begin before the last batch settled");
  candidates_.assign(count, Candidate{});
  unsettled_ = count;
  pending_.assign(order.begin(), order.end());
}

bool Schedule::threw_on(std::size_t item, std::size_t w) const {
  const auto& tried = candidates_[item].failed_on;
  return std::find(tried.begin(), tried.end(), ranks_[w]) != tried.end();
}

Assignment Schedule::send(std::size_t w, Request request, bool copy) {
  Assignment a{next_request_++, request.items, copy};
  ++outstanding_[w];
  for (const std::size_t i : request.items) ++candidates_[i].copies;
  requests_.emplace(a.request_id, std::move(request));
  return a;
}

std::optional<Assignment> Schedule::next_request(std::size_t w, std::size_t size) {
  if (outstanding_[w] >= in_flight_) return std::nullopt;
  Request request{w, {}, false};
  for (auto it = pending_.begin(); it != pending_.end() && request.items.size() < size;) {
    const bool retry = !candidates_[*it].failed_on.empty();
    if ((retry && !request.items.empty()) || threw_on(*it, w)) {
      ++it;
      continue;
    }
    request.items.push_back(*it);
    it = pending_.erase(it);
    if (retry) break;
  }
  if (request.items.empty()) return std::nullopt;
  return send(w, std::move(request), false);
}

std::optional<Assignment> Schedule::next_copy(std::size_t w) {
  if (!pending_.empty() || outstanding_[w] > 0) return std::nullopt;
  for (;;) {
    std::uint64_t oldest = 0;
    for (const auto& [id, request] : requests_)
      if (!request.copied && request.worker != w && (oldest == 0 || id < oldest)) oldest = id;
    if (oldest == 0) return std::nullopt;
    Request& original = requests_.at(oldest);
    original.copied = true;
    Request copy{w, {}, true};
    for (const std::size_t i : original.items)
      if (!candidates_[i].settled && !threw_on(i, w)) copy.items.push_back(i);
    if (!copy.items.empty()) return send(w, std::move(copy), true);
    // nothing of it left to copy: look at the next
  }
}

Decision Schedule::decide(std::size_t item, std::size_t w, bool threw) {
  Candidate& c = candidates_[item];
  --c.copies;
  if (c.settled) return Decision::superseded;
  if (threw) {
    c.failed_on.push_back(ranks_[w]);
    if (c.copies > 0) return Decision::waiting;
    if (static_cast<int>(c.failed_on.size()) < max_attempts_) {
      pending_.push_front(item);
      return Decision::retried;
    }
  }
  c.settled = true;
  --unsettled_;
  return threw ? Decision::gave_up : Decision::settled;
}

std::vector<Decision> Schedule::answer(std::size_t w, std::uint64_t request_id, std::span<const AnswerItem> items) {
  const auto unsent = [&] {
    return ScheduleError(ranks_[w], "rank " + std::to_string(ranks_[w]) + " answered request " +
                                        std::to_string(request_id) + ", which it was not sent");
  };
  if (const auto late = late_.find(request_id); late != late_.end()) {
    if (late->second != w) throw unsent();
    --outstanding_[w];
    late_.erase(late);
    return {};
  }
  const auto found = requests_.find(request_id);
  if (found == requests_.end() || found->second.worker != w || items.size() != found->second.items.size())
    throw unsent();
  for (const AnswerItem& a : items)
    if (std::find(found->second.items.begin(), found->second.items.end(), a.item) == found->second.items.end())
      throw ScheduleError(ranks_[w], "rank " + std::to_string(ranks_[w]) + " answered request " +
                                         std::to_string(request_id) + " for a candidate it did not hold");
  requests_.erase(found);
  --outstanding_[w];
  std::vector<Decision> decisions;
  for (const AnswerItem& a : items) decisions.push_back(decide(a.item, w, a.threw));
  return decisions;
}

void Schedule::end() {
  for (const auto& [id, request] : requests_) late_.emplace(id, request.worker);
  requests_.clear();
}

}  // namespace springbok::master
