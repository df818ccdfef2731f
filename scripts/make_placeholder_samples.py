#!/usr/bin/env python3
"""Writes the small placeholder sample files in resources/samples/.

They stand in for the simulated sample session until the stroke simulator exists: a 4 s
recording of one IMU (Xsens MT Manager 2019 text export, 100 Hz: still, a pendulum swing,
still) and the matching marker file (Vicon Nexus CSV, 4 plate markers, 100 Hz). The motion
is a plain pendulum; it is a file-format sample, not a validation data set.
"""
import math
import os

out = os.path.join(os.path.dirname(__file__), "..", "resources", "samples")
os.makedirs(out, exist_ok=True)
rate = 100.0
n = 400
g = 9.81

def swing_angle(t):
    # 1.5 s still, 1 s pendulum swing (backswing and through), 1.5 s still.
    if t < 1.5 or t > 2.5:
        return 0.0
    s = (t - 1.5) / 1.0
    return 0.25 * math.sin(2 * math.pi * s) * math.sin(math.pi * s)

def swing_rate(t, h=1e-4):
    return (swing_angle(t + h) - swing_angle(t - h)) / (2 * h)

with open(os.path.join(out, "shaft_imu_mtmanager.txt"), "w", newline="\n") as f:
    f.write("// General information:\n//  MT Manager version: 2019.2.0\n"
            "// Device information:\n//  DeviceId: 00B40001\n//  ProductCode: MTW2-3A7G6\n"
            "// Device settings:\n//  Filter Profile: human(46.1)\n"
            "// Coordinate system: ENU\n")
    f.write("PacketCounter\tSampleTimeFine\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\n")
    for k in range(n):
        t = k / rate
        a = swing_angle(t)
        w = swing_rate(t)
        # Sensor 0.8 m below a fixed pivot, swinging about x: specific force in the sensor
        # frame (gravity plus centripetal acceleration along the shaft).
        radius = 0.8
        alpha = (swing_rate(t + 1e-4) - swing_rate(t - 1e-4)) / 2e-4
        f_z = g * math.cos(a) + radius * w * w
        f_y = -g * math.sin(a) + radius * alpha
        f.write(f"{(1000 + k) % 65536:05d}\t{(123456 + k * 100) % 2**32}\t"
                f"{0.0:.6f}\t{f_y:.6f}\t{f_z:.6f}\t{w:.6f}\t{0.0:.6f}\t{0.0:.6f}\n")

markers = ["putter:plate1", "putter:plate2", "putter:plate3", "putter:plate4"]
offsets = [(0.02, 0.02, 0.0), (-0.02, 0.02, 0.0), (-0.02, -0.02, 0.0), (0.02, -0.02, 0.0)]
with open(os.path.join(out, "putter_markers_nexus.csv"), "w", newline="\n") as f:
    f.write("Trajectories\n100\n")
    f.write(",," + ",".join(m + ",," for m in markers).rstrip(",") + "\n")
    f.write("Frame,Sub Frame" + ",X,Y,Z" * len(markers) + "\n")
    f.write(",," + ",".join(["mm"] * 3 * len(markers)) + "\n")
    for k in range(n):
        t = k / rate
        a = swing_angle(t)
        row = [str(k + 1), "0"]
        for (dx, dy, dz) in offsets:
            y = 0.8 * math.sin(a) + dy * math.cos(a)
            z = 1.0 - 0.8 * math.cos(a) + dy * math.sin(a)
            row += [f"{1000 * (0.5 + dx):.5f}", f"{1000 * (0.3 + y):.5f}", f"{1000 * z:.5f}"]
        f.write(",".join(row) + "\n")
