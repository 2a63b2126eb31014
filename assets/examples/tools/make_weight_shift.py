#!/usr/bin/env python3
"""Writes assets/examples/weight-shift.tsv: a SYNTHETIC recording of a person shifting weight.

Not a measurement: a deterministic kinematic model (no randomness), made so that the bundled
import and assessment examples have a plausible input in D-Flow's text format
(docs/recording-format.md). 60 s at 50 Hz of a person standing on both feet:

  - the legs sway as one inverted pendulum about the ankles (the ankle strategy; both legs stay
    parallel, the hips level), side to side by a lean of about 2 degrees at 0.2 and 0.27 Hz and
    forwards and backwards by about 1.4 degrees at 0.1 and 0.23 Hz: the hips move by some 3 cm
    sideways and 2 cm forwards, the centre of gravity of eq. (24)-(25) by about three quarters
    of that; a physiological tremor of a few tenths of a millimetre keeps frames from repeating;
  - the trunk sways on the hips: roll about 2 degrees (0.2 and 0.3 Hz), pitch 2 degrees forwards
    plus 1.5 degrees at 0.12 Hz;
  - at 28 s a nudge from behind: the body leans forwards by up to 2 degrees and the trunk flexes
    by up to 3 degrees, a 0.5 Hz oscillation damped with a time constant of 1 s; events A (28 s,
    the nudge) and B (34 s, recovered) mark it, so the phases before, during and after exist;
  - two short losses the reader bridges: the right knee's marker is lost from 12.40 s to
    12.50 s (its cells written as NaN), and the motion capture drops the frames from 46.00 s to
    46.06 s (D-Flow then holds every marker at its last value: repeated frames).

The joints are placed as a standing adult's: ankles 0.08 m above the floor and 0.2 m apart, knees
0.5 m up and 3 cm ahead of the line from ankle to hip, hips 0.9 m up and 0.2 m apart. D-Flow's
axes: X right, Y up, Z backward, metres, origin on the floor between the feet; values with
"%1.6f" as D-Flow writes them. The two force plates' vertical forces (a 70 kg person's weight
shared by the feet) and the frame number show the columns a reader ignores.

Run by hand from the repository root:  python3 assets/examples/tools/make_weight_shift.py
(an argument writes to that file instead; the tests compare its output with the committed file).
"""

import math
import os
import sys

RATE_HZ = 50
DURATION_S = 60.0
DEG = math.pi / 180.0
WEIGHT_N = 70.0 * 9.80665
ANKLE_HEIGHT_M = 0.08
HALF_WIDTH_M = 0.10
KNEE_ABOVE_ANKLE_M = 0.42
KNEE_AHEAD_M = 0.03
HIP_ABOVE_ANKLE_M = 0.82
NUDGE_S = 28.0
RECOVERED_S = 34.0
LOST_KNEE_S = (12.40, 12.50)
DROPPED_FRAMES_S = (46.00, 46.06)
FIRST_FRAME = 15230


def sine(amplitude, frequency_hz, phase, t):
    return amplitude * math.sin(2.0 * math.pi * frequency_hz * t + phase)


def nudge(t):
    """The response to the nudge: 0 before it, then a damped 0.5 Hz oscillation peaking near 1."""
    if t < NUDGE_S:
        return 0.0
    u = t - NUDGE_S
    return 1.6 * math.exp(-u / 1.0) * math.sin(2.0 * math.pi * 0.5 * u)


def lean(t):
    """The legs' lean to the right and forwards [rad]."""
    right = sine(1.6, 0.2, 0.0, t) + sine(0.5, 0.27, 1.0, t)
    forwards = 0.4 + sine(1.0, 0.1, 0.5, t) + sine(0.4, 0.23, 2.0, t) + 2.0 * nudge(t)
    return right * DEG, forwards * DEG


def trunk(t):
    """Trunk.Roll (leaning right) and Trunk.Pitch (leaning forwards) [deg]."""
    roll = sine(1.5, 0.2, 0.4, t) + sine(0.7, 0.3, 2.2, t)
    pitch = 2.0 + sine(1.5, 0.12, 0.9, t) + 3.0 * nudge(t)
    return roll, pitch


def tremor(t, k):
    """A few tenths of a millimetre at 0.7 to 1.9 Hz, different for every coordinate k [m]."""
    return 0.0002 * math.sin(2.0 * math.pi * (0.7 + 0.05 * k) * t + 0.9 * k) \
        + 0.0001 * math.sin(2.0 * math.pi * (1.3 + 0.07 * k) * t + 2.3 * k)


def leg_point(ankle_x, up, ahead, right, forwards):
    """A point of a leg `up` above its ankle and `ahead` of it, the leg leaning; D-Flow's axes."""
    # Lean forwards: about X (right), the top towards -Z; then to the right: about Z, towards +X.
    y = up * math.cos(forwards) - ahead * math.sin(forwards)
    z = -(up * math.sin(forwards) + ahead * math.cos(forwards))
    x = y * math.sin(right)
    y = y * math.cos(right)
    return [ankle_x + x, ANKLE_HEIGHT_M + y, z]


def joints(t):
    """LHip, RHip, LKnee, RKnee, LAnkle, RAnkle, each X, Y, Z [m]."""
    right, forwards = lean(t)
    points = {}
    for side, ankle_x in (("L", -HALF_WIDTH_M), ("R", HALF_WIDTH_M)):
        points[side + "Hip"] = leg_point(ankle_x, HIP_ABOVE_ANKLE_M, 0.0, right, forwards)
        points[side + "Knee"] = leg_point(ankle_x, KNEE_ABOVE_ANKLE_M, KNEE_AHEAD_M, right,
                                          forwards)
        points[side + "Ankle"] = [ankle_x, ANKLE_HEIGHT_M, 0.0]
    values = []
    for name in ("LHip", "RHip", "LKnee", "RKnee", "LAnkle", "RAnkle"):
        values += points[name]
    # The ankles stay on the floor; the tremor moves the rest.
    return [v + (tremor(t, k) if k < 12 else 0.0) for k, v in enumerate(values)]


def forces(values):
    """The left and right plates' vertical forces [N]: the weight shared by the hips' X."""
    lateral = (values[0] + values[3]) / 2.0
    share = 0.5 + lateral / (2.0 * HALF_WIDTH_M)
    return [WEIGHT_N * (1.0 - share), WEIGHT_N * share]


def cell(value):
    text = "%1.6f" % value
    # No "-0.000000": the same text on every platform and Python.
    return text[1:] if text.startswith("-") and float(text) == 0.0 else text


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "weight-shift.tsv")
    names = []
    for joint in ("LHip", "RHip", "LKnee", "RKnee", "LAnkle", "RAnkle"):
        names += [joint + ".PosX", joint + ".PosY", joint + ".PosZ"]
    lines = ["# Synthetic weight shifting with a nudge (not a measurement), made by "
             "assets/examples/tools/make_weight_shift.py",
             "\t".join(["TimeStamp", "FrameNumber"] + names
                       + ["Trunk.Roll", "Trunk.Pitch", "FP1.ForY", "FP2.ForY"])]
    count = int(round(DURATION_S * RATE_HZ))
    held = None
    for k in range(count + 1):
        t = k / RATE_HZ
        if abs(t - NUDGE_S) < 1e-9:
            lines.append("# EVENT A - COUNT 1")
        if abs(t - RECOVERED_S) < 1e-9:
            lines.append("# EVENT B - COUNT 1")
        values = joints(t) + list(trunk(t))
        plates = forces(values)
        marker_cells = [cell(v) for v in values]
        if DROPPED_FRAMES_S[0] - 1e-9 <= t <= DROPPED_FRAMES_S[1] + 1e-9:
            marker_cells = held
        else:
            held = marker_cells
        if LOST_KNEE_S[0] - 1e-9 <= t <= LOST_KNEE_S[1] + 1e-9:
            marker_cells = marker_cells[:9] + ["NaN"] * 3 + marker_cells[12:]
        lines.append("\t".join([cell(t), str(FIRST_FRAME + k)] + marker_cells
                               + [cell(f) for f in plates]))
    with open(path, "w", newline="\n") as out:
        out.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
