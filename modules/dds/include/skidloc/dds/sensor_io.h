#pragma once
// Sensor data over DDS, as a ROS 2 robot publishes it: sensor_msgs/Imu on rt/imu/data and
// sensor_msgs/JointState on rt/joint_states (wheel joints by name; positions in rad, velocities
// in rad/s). SensorPublisher turns MRPT observations into those (`skidloc play`);
// SensorSubscriber turns them back into MRPT observations for the pipeline (`skidloc live`),
// so that live mode runs exactly what replay runs.
//  - CObservationIMU ↔ Imu (angular velocity, linear acceleration; orientation unknown:
//    orientation_covariance[0] = −1, as ROS specifies);
//  - CObservationOdometry with absolute encoder ticks ↔ JointState positions = ticks·2π/N
//    (N: the robot's encoder ticks per revolution), velocities from consecutive readings;
//  - CActionSkidSteerMovement → JointState velocities only → CActionSkidSteerMovement over
//    the interval since the previous JointState.
// Stamps are carried exactly (MRPT's 100 ns clock in builtin_interfaces/Time).

#include <skidloc/dds/dds_options.h>

#include <mrpt/obs/CAction.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/serialization/CSerializable.h>

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>

namespace skidloc::dds
{
class SensorPublisher
{
public:
	SensorPublisher(const DdsOptions& o, long encoder_ticks_per_rev);
	~SensorPublisher();
	/** Publishes `o` if it is one of the types above; returns whether it did. Optional
	 *  `sent_ns` receives the steady-clock time of the write [ns]. */
	bool publish(const mrpt::obs::CObservation& o, long long* sent_ns = nullptr);
	bool publish(const mrpt::obs::CAction& a, long long* sent_ns = nullptr);
	/** Waits until both topics have at least `n` matched readers (at most `timeout` s), then
	 *  0.5 s more: discovery is two-way, this writer may know a reader before the reader
	 *  knows it, and what a reader gets from an unknown writer waits for a heartbeat. */
	bool waitForSubscribers(double timeout, int n = 1);
	/** Waits until every sample is acknowledged by the matched readers (at most `timeout` s). */
	bool flush(double timeout);
	std::size_t published() const;

private:
	class Impl;
	std::unique_ptr<Impl> impl_;
};

class SensorSubscriber
{
public:
	using Sink = std::function<void(const mrpt::serialization::CSerializable::Ptr&)>;
	using Report = std::function<void(const std::string&)>;
	/** `sink` receives each sample as an MRPT object, `report` one line per notable event
	 *  (publisher lost / back, a JointState without the wheel joints: said once). Both are
	 *  called on Fast DDS's threads. */
	SensorSubscriber(const DdsOptions& o, long encoder_ticks_per_rev, Sink sink, Report report);
	~SensorSubscriber();
	/** Received, skipped (by reason), publisher lost/back counts. */
	nlohmann::json stats() const;
	/** Publishers currently matched on the IMU and joint-state topics. */
	int matchedPublishers() const;

private:
	class Impl;
	std::unique_ptr<Impl> impl_;
};

/** Monotonic clock [ns] (std::chrono::steady_clock), shared by the processes of a machine. */
long long monotonicNs();

}  // namespace skidloc::dds
