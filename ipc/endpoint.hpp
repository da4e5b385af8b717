#pragma once
// A typed DDS writer and reader of a topic with its QoS: one of needlesteer's (ipc/topics.hpp), or
// any other named at run time, such as a standard ROS 2 topic (ipc/ros2_topics.hpp). needlesteer's
// samples are fixed-size types: writing and taking copy them, with no allocation. A ROS 2 type's
// sequences and strings are allocated by Cyclone in the reader's own samples the first time and
// reused after (grown when a longer one comes), and freed with the reader.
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

/// A topic as DDS names it ("rt/joint_states"), its type and its QoS.
struct TopicSpec {
  std::string name;
  const dds_topic_descriptor_t* descriptor = nullptr;
  TopicQos qos;
};

/// One of needlesteer's topics (ipc/topics.hpp), in the participant's robot namespace.
template <class Sample>
TopicSpec native_topic(const Participant& participant) {
  return {participant.topic_name(Topic<Sample>::name), Topic<Sample>::descriptor,
          Topic<Sample>::qos};
}

namespace detail {
using QosPtr = std::unique_ptr<dds_qos_t, decltype(&dds_delete_qos)>;
inline QosPtr qos_of(const TopicQos& qos) { return {make_qos(qos), &dds_delete_qos}; }
inline dds_entity_t topic_of(const Participant& participant, const TopicSpec& topic) {
  return create_topic(participant.get(), topic.descriptor, topic.name.c_str(), topic.qos);
}
}  // namespace detail

template <class Sample>
class Writer {
 public:
  /// Its user data is the participant's identity: who writes, for the others' discovery.
  Writer(const Participant& participant, const TopicSpec& topic)
      : writer_(checked(dds_create_writer(participant.get(), detail::topic_of(participant, topic),
                                          writer_qos(participant, topic.qos).get(), nullptr),
                        "DDS writer on " + topic.name)) {}
  explicit Writer(const Participant& participant)
      : Writer(participant, native_topic<Sample>(participant)) {}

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
  static detail::QosPtr writer_qos(const Participant& participant, const TopicQos& topic_qos) {
    detail::QosPtr qos = detail::qos_of(topic_qos);
    if (!participant.identity().empty()) {
      dds_qset_userdata(qos.get(), participant.identity().data(), participant.identity().size());
    }
    return qos;
  }
  Entity writer_;
};

template <class Sample>
class Reader {
 public:
  Reader(const Participant& participant, const TopicSpec& topic)
      : descriptor_(topic.descriptor),
        reader_(checked(dds_create_reader(participant.get(), detail::topic_of(participant, topic),
                                          detail::qos_of(reader_qos(topic.qos)).get(), nullptr),
                        "DDS reader on " + topic.name)),
        waitset_(checked(dds_create_waitset(participant.get()), "DDS waitset")) {
    checked(dds_waitset_attach(waitset_.get(), reader_.get(), reader_.get()), "DDS waitset attach");
    checked(dds_set_status_mask(reader_.get(), DDS_DATA_AVAILABLE_STATUS), "DDS status mask");
  }
  explicit Reader(const Participant& participant)
      : Reader(participant, native_topic<Sample>(participant)) {}
  /// Frees what Cyclone allocated in the samples (a ROS 2 type's sequences and strings).
  ~Reader() {
    for (Sample& sample : buffer_) {
      dds_sample_free(&sample, descriptor_, DDS_FREE_CONTENTS);
    }
  }
  Reader(const Reader&) = delete;  // pointers_ point into buffer_
  Reader& operator=(const Reader&) = delete;
  Reader(Reader&&) = delete;
  Reader& operator=(Reader&&) = delete;

  /// Takes every sample waiting; `newest` gets the last valid one. The number of valid samples.
  /// For needlesteer's fixed-size types (a copy of a ROS 2 sample would share the reader's
  /// buffers: take_each is for those).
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
  const dds_topic_descriptor_t* descriptor_ = nullptr;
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
