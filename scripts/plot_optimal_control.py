#!/usr/bin/env python3
"""Plots the optimal_control_reaching tutorial's solution (docs/images/optimal_control.png): the cost after each
box-FDDP iteration, the joint torques over the horizon as fractions of their effort limits, and the tool point's
distance to the target sphere.

Usage: plot_optimal_control.py OUTPUT.png [--check]
Needs the built Python module (the workspace's devel space sourced) and matplotlib (Debian's python3-matplotlib).
With --check the script also reads the picture back and fails unless each of its three panels holds drawn curves:
the test command runs it so, on a temporary file."""

import argparse
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.image
import matplotlib.pyplot as plt
import numpy as np

import gafro

# The tutorial's problem (gafro_examples/src/optimal_control_reaching.cpp): from rest at "ready", the point 5 cm beyond
# the tool centre point onto a sphere of 5 cm about (0.4, 0.2, 0.5), 100 nodes of 0.01 s.
TOOL = (0.0, 0.0, 0.05)
CENTRE = (0.4, 0.2, 0.5)
RADIUS = 0.05
NODES, DT = 100, 0.01
# Panel backgrounds, so that --check can tell the panels from the figure around them.
PANEL_COLOURS = ("#f4f4ff", "#f4fff4", "#fff4f4")


def solve():
    robot = gafro.FrankaEmikaRobot()
    x0 = np.concatenate([robot.getNamedConfiguration("ready"), np.zeros(7)])
    tool = gafro.Point(*TOOL)
    target = gafro.Sphere(gafro.Point(*CENTRE), RADIUS)
    result = gafro.solveOptimalControl(robot, gafro.SingleManipulatorTarget(robot, tool, target), x0, nodes=NODES, dt=DT)
    effort = np.array([robot.getJoint(name).getLimits().effort for name in robot.getJointNames()])
    # The tool point's distance to the sphere's surface at each node, from the forward kinematics of the states.
    distance = []
    for x in result.xs:
        motor = robot.getEEMotor(x[:7])
        point = motor.apply(tool).getEuclideanPoint()
        distance.append(abs(np.linalg.norm(np.asarray(point) - np.asarray(CENTRE)) - RADIUS))
    return result, effort, np.array(distance)


def plot(result, effort, distance, output):
    figure, axes = plt.subplots(1, 3, figsize=(14.5, 3.8), dpi=100)
    costs = np.asarray(result.costs)
    axes[0].semilogy(np.arange(len(costs)), costs, "o-", color="tab:blue")
    axes[0].set_xlabel("iteration")
    axes[0].set_ylabel("total cost")
    axes[0].set_title(f"box-FDDP: {result.status}, {result.iterations} iterations")
    time = DT * np.arange(NODES)
    for j in range(7):
        axes[1].plot(time, np.asarray(result.us)[:, j] / effort[j], label=f"joint {j + 1}")
    axes[1].axhline(1.0, color="k", linestyle="--", linewidth=0.8)
    axes[1].axhline(-1.0, color="k", linestyle="--", linewidth=0.8)
    axes[1].set_ylim(-1.1, 1.1)
    axes[1].set_xlabel("time (s)")
    axes[1].set_ylabel("torque / effort limit")
    axes[1].set_title("joint torques (dashed: the limits)")
    # Beside the panel, not on it: the check counts the curves' pixels inside the panel.
    axes[1].legend(fontsize=7, ncol=1, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    axes[2].semilogy(DT * np.arange(len(distance)), np.maximum(distance, 1e-9), color="#17becf")
    axes[2].set_xlabel("time (s)")
    axes[2].set_ylabel("distance to the sphere (m)")
    axes[2].set_title(f"tool point: {distance[-1]:.1e} m at the end")
    for ax, colour in zip(axes, PANEL_COLOURS):
        ax.set_facecolor(colour)
        ax.grid(True, which="both", linewidth=0.3)
    figure.tight_layout()
    figure.savefig(output)
    plt.close(figure)


# The curves' colours per panel (matplotlib's tab10): the cost in blue, the seven torques in the first seven colours,
# the distance in cyan (a colour of no torque, whose legend stands beside it). The grid and the limits' lines are grey and black: a panel without its curves fails the check.
TAB10 = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2")
CURVE_COLOURS = (TAB10[:1], TAB10, ("#17becf",))


def rgb(colour):
    return np.array([int(colour[i:i + 2], 16) / 255.0 for i in (1, 3, 5)])


def check(output):
    """Each panel is in the picture (its background) and holds its curves: pixels of each curve colour inside it."""
    image = matplotlib.image.imread(output)[:, :, :3]
    problems = []
    for background_colour, curves in zip(PANEL_COLOURS, CURVE_COLOURS):
        panel = np.all(np.abs(image - rgb(background_colour)) < 2.0 / 255.0, axis=2)
        if panel.sum() < 5000:
            problems.append(f"panel {background_colour}: missing ({panel.sum()} pixels of its background)")
            continue
        rows, columns = np.where(panel.any(axis=1))[0], np.where(panel.any(axis=0))[0]
        box = image[rows[0]:rows[-1] + 1, columns[0]:columns[-1] + 1]
        # Curves may cover each other (torques near zero): most of a panel's colours must show, not all.
        drawn = [int(np.all(np.abs(box - rgb(curve)) < 0.08, axis=2).sum()) for curve in curves]
        shown = sum(count >= 30 for count in drawn)
        if shown < min(len(curves), 4):
            problems.append(f"panel {background_colour}: {shown} of its {len(curves)} curves drawn (pixels per colour: {drawn})")
    return problems


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("output")
    parser.add_argument("--check", action="store_true")
    arguments = parser.parse_args()
    result, effort, distance = solve()
    plot(result, effort, distance, arguments.output)
    print(f"wrote {arguments.output}: {len(result.costs)} costs, largest torque "
          f"{100 * np.abs(np.asarray(result.us) / effort).max():.0f} % of its limit, final distance {distance[-1]:.2e} m")
    if arguments.check:
        problems = check(arguments.output)
        if distance[-1] > 1e-4:
            problems.append(f"the tool ends {distance[-1]:.2e} m from the sphere, more than 1e-4")
        for problem in problems:
            print(problem, file=sys.stderr)
        return 1 if problems else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
