#include "master/schedule.hpp"

#include <algorithm>
#include <iterator>

namespace springbok::master {

Schedule::Schedule(std::vector<int> ranks, int in_flight, int max_attempts)
    : ranks_(std::move(ranks)),
      in_flight_(std::max(1, in_flight)),
      max_attempts_(std::max(1, std::min<int>(max_attempts, static_cast<int>(ranks_.size())))),
      outstanding_(ranks_.size(), 0) {}

void Schedule::add(std::span<const IndividualId> ids, std::uint64_t priority) {
  for (const IndividualId id : ids)
    if (!candidates_.emplace(id, Candidate{priority, false, 0, false, {}}).second)
      throw std::logic_error("Schedule::add: candidate " + id_name(id) + " is held already");
  auto at = pending_.end();
  while (at != pending_.begin() && candidates_.at(*std::prev(at)).priority > priority) --at;
  pending_.insert(at, ids.begin(), ids.end());
}

bool Schedule::threw_on(IndividualId id, std::size_t w) const {
  const auto& tried = candidates_.at(id).failed_on;
  return std::find(tried.begin(), tried.end(), ranks_[w]) != tried.end();
}

Assignment Schedule::send(std::size_t w, Request request, bool copy) {
  Assignment a{next_request_++, request.ids, copy};
  ++outstanding_[w];
  for (const IndividualId id : request.ids) ++candidates_.at(id).copies;
  requests_.emplace(a.request_id, std::move(request));
  return a;
}

std::optional<Assignment> Schedule::next_request(std::size_t w, std::size_t size) {
  if (outstanding_[w] >= in_flight_) return std::nullopt;
  Request request{w, {}, false, false};
  for (auto it = pending_.begin(); it != pending_.end() && request.ids.size() < size;) {
    const bool retry = !candidates_.at(*it).failed_on.empty();
    if ((retry && !request.ids.empty()) || threw_on(*it, w)) {
      ++it;
      continue;
    }
    request.ids.push_back(*it);
    candidates_.at(*it).taken_back = false;
    it = pending_.erase(it);
    if (retry) break;
  }
  if (request.ids.empty()) return std::nullopt;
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
    Request copy{w, {}, true, false};
    for (const IndividualId id : original.ids)
      if (!candidates_.at(id).settled && !threw_on(id, w)) copy.ids.push_back(id);
    if (!copy.ids.empty()) return send(w, std::move(copy), true);
    // nothing of it left to copy: look at the next
  }
}

std::size_t Schedule::take_back(std::size_t w) {
  std::vector<std::uint64_t> held;
  for (const auto& [id, request] : requests_)
    if (request.worker == w) held.push_back(id);
  std::sort(held.begin(), held.end());
  std::deque<IndividualId> back;   // in the order they were sent
  std::size_t taken = 0;
  for (const std::uint64_t r : held) {
    Request& request = requests_.at(r);
    if (request.taken_back) continue;
    request.taken_back = true;
    request.copied = true;   // an idle worker has no need to copy it as well
    ++taken;
    for (const IndividualId id : request.ids) {
      Candidate& c = candidates_.at(id);
      if (c.settled || c.taken_back) continue;
      c.taken_back = true;
      back.push_back(id);
    }
  }
  pending_.insert(pending_.begin(), back.begin(), back.end());
  return taken;
}

Decided Schedule::decide(IndividualId id, std::size_t w, bool threw) {
  const auto found = candidates_.find(id);
  Candidate& c = found->second;
  --c.copies;
  Decided d{Decision::superseded, {}};
  if (!c.settled) {
    if (threw) c.failed_on.push_back(ranks_[w]);
    // taken back from a silent worker: it is pending already, for a worker it has not thrown on
    if (threw && (c.copies > 0 || c.taken_back)) return {Decision::waiting, {}};
    if (c.taken_back) {
      // the silent worker answered first: its answer counts, and the candidate is no longer pending
      pending_.erase(std::find(pending_.begin(), pending_.end(), id));
      c.taken_back = false;
    }
    if (threw && static_cast<int>(c.failed_on.size()) < max_attempts_) {
      pending_.push_front(id);
      return {Decision::retried, c.failed_on};
    }
    c.settled = true;
    d = threw ? Decided{Decision::gave_up, c.failed_on} : Decided{Decision::settled, {}};
  }
  if (c.copies == 0) candidates_.erase(found);
  return d;
}

std::vector<Decided> Schedule::answer(std::size_t w, std::uint64_t request_id, std::span<const AnswerItem> items) {
  const std::string rank = std::to_string(ranks_[w]);
  const auto found = requests_.find(request_id);
  if (found == requests_.end() || found->second.worker != w)
    throw ScheduleError(ranks_[w], "rank " + rank + " answered request " + std::to_string(request_id) +
                                       ", which it was not sent");
  const std::vector<IndividualId>& held = found->second.ids;
  if (items.size() != held.size())
    throw ScheduleError(ranks_[w], "rank " + rank + " answered request " + std::to_string(request_id) + " with " +
                                       std::to_string(items.size()) + " results for " +
                                       std::to_string(held.size()) + " candidates");
  for (const AnswerItem& a : items)
    if (std::find(held.begin(), held.end(), a.id) == held.end())
      throw ScheduleError(ranks_[w], "rank " + rank + " answered for individual " + id_name(a.id) +
                                         ", which it was not sent in request " + std::to_string(request_id));
  std::vector<IndividualId> answered;
  for (const AnswerItem& a : items) answered.push_back(a.id);
  std::vector<IndividualId> sent = held;
  std::sort(answered.begin(), answered.end());
  std::sort(sent.begin(), sent.end());
  if (answered != sent)
    throw ScheduleError(ranks_[w], "rank " + rank + " answered request " + std::to_string(request_id) +
                                       " for a candidate twice");
  requests_.erase(found);
  --outstanding_[w];
  std::vector<Decided> decisions;
  for (const AnswerItem& a : items) decisions.push_back(decide(a.id, w, a.threw));
  return decisions;
}

void Schedule::abandon() {
  // those taken back from a silent worker are held by its requests still
  for (const IndividualId id : pending_)
    if (candidates_.at(id).copies == 0) candidates_.erase(id);
  pending_.clear();
  for (auto& [id, c] : candidates_) c.settled = true;
}

}  // namespace springbok::master
