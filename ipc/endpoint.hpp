#pragma once
// A typed DDS writer and reader of one of needlesteer's topics (ipc/topics.hpp), with the topic's
// QoS. The samples are fixed-size types: writing and taking copy them, with no allocation.
// Neither is for the control thread: dds_write sends synchronously (ARCHITECTURE.md section 3);
// the control thread hands its samples to a publisher thread through an SpscQueue.
#include <array>
#include <chrono>
#include <memory>
#include <string>

#include "ipc/dds_error.hpp"
#include "ipc/entity.hpp"
#include "ipc/participant.hpp"
#include "ipc/topics.hpp"

namespace needlesteer::ipc {

namespace detail {
using QosPtr = std::unique_ptr<dds_qos_t, decltype(&dds_delete_qos)>;
inline QosPtr qos_of(const TopicQos& qos) { return {make_qos(qos), &dds_delete_qos}; }
}  // namespace detail

template <class Sample>
class Writer {
 public:
  /// Its user data is the participant's identity: who writes, for the others' discovery.
  explicit Writer(const Participant& participant)
      : writer_(checked(dds_create_writer(participant.get(), topic(participant),
                                          writer_qos(participant).get(), nullptr),
                        "DDS writer on " + participant.topic_name(Topic<Sample>::name))) {}

  /// Publishes the sample; false when DDS refused it (the reason is in the return code).
  bool write(const Sample& sample) { return dds_write(writer_.get(), &sample) == DDS_RETCODE_OK; }

  /// The number of readers matched so far.
  [[nodiscard]] int matched_readers() const {
    dds_publication_matched_status_t status{};
    dds_get_publication_matched_status(writer_.get(), &status);
    return static_cast<int>(status.current_count);
  }

  [[nodiscard]] dds_entity_t get() const { return writer_.get(); }

 private:
  static detail::QosPtr writer_qos(const Participant& participant) {
    detail::QosPtr qos = detail::qos_of(Topic<Sample>::qos);
    if (!participant.identity().empty()) {
      dds_qset_userdata(qos.get(), participant.identity().data(), participant.identity().size());
    }
    return qos;
  }
  static dds_entity_t topic(const Participant& participant) {
    return create_topic(participant.get(), Topic<Sample>::descriptor,
                        participant.topic_name(Topic<Sample>::name).c_str(), Topic<Sample>::qos);
  }
  Entity writer_;
};

template <class Sample>
class Reader {
 public:
  explicit Reader(const Participant& participant)
      : reader_(checked(
            dds_create_reader(participant.get(),
                              create_topic(participant.get(), Topic<Sample>::descriptor,
                                           participant.topic_name(Topic<Sample>::name).c_str(),
                                           Topic<Sample>::qos),
                              detail::qos_of(reader_qos(Topic<Sample>::qos)).get(), nullptr),
            "DDS reader on " + participant.topic_name(Topic<Sample>::name))),
        waitset_(checked(dds_create_waitset(participant.get()), "DDS waitset")) {
    checked(dds_waitset_attach(waitset_.get(), reader_.get(), reader_.get()), "DDS waitset attach");
    checked(dds_set_status_mask(reader_.get(), DDS_DATA_AVAILABLE_STATUS), "DDS status mask");
  }

  /// Takes every sample waiting; `newest` gets the last valid one. The number of valid samples.
  int take_newest(Sample& newest) {
    return take_each([&](const Sample& sample) { newest = sample; });
  }

  /// Takes every sample waiting, calling each(sample) on each valid one in order. Their number.
  template <class Each>
  int take_each(Each&& each) {
    int valid = 0;
    for (;;) {
      const int n = dds_take(reader_.get(), pointers_.data(), infos_.data(), kBatch, kBatch);
      for (int i = 0; i < n; ++i) {
        if (infos_[static_cast<std::size_t>(i)].valid_data) {
          each(buffer_[static_cast<std::size_t>(i)]);
          ++valid;
        }
      }
      if (n < static_cast<int>(kBatch)) {
        return valid;
      }
    }
  }

  /// Waits up to `timeout` for data, then take_newest (0 when none came).
  int wait_newest(Sample& newest, std::chrono::nanoseconds timeout) {
    if (dds_waitset_wait(waitset_.get(), nullptr, 0, timeout.count()) <= 0) {
      return 0;
    }
    return take_newest(newest);
  }

  /// The number of writers matched so far.
  [[nodiscard]] int matched_writers() const {
    dds_subscription_matched_status_t status{};
    dds_get_subscription_matched_status(reader_.get(), &status);
    return static_cast<int>(status.current_count);
  }

  [[nodiscard]] dds_entity_t get() const { return reader_.get(); }

 private:
  static constexpr std::size_t kBatch = 16;
  Entity reader_;
  Entity waitset_;
  std::array<Sample, kBatch> buffer_{};
  std::array<void*, kBatch> pointers_ = [this] {
    std::array<void*, kBatch> p{};
    for (std::size_t i = 0; i < kBatch; ++i) {
      p[i] = &buffer_[i];
    }
    return p;
  }();
  std::array<dds_sample_info_t, kBatch> infos_{};
};

}  // namespace needlesteer::ipc
