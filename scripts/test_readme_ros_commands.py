#!/usr/bin/env python3
"""Runs the README's ROS command blocks as written, one block after another, and fails on the first that does not work.

Each ```bash block of the README's "## ROS" section runs in a scratch directory holding robot.urdf (the NAO of
gafro/tests/robots/real, as the README says), with a display (Xvfb) for rviz. Commands that run until stopped
(roscore, roslaunch, the nodes, rviz, tf_echo, and any line ending in &) start in the background and must still
be running a few seconds later (roslaunch: until the services it offers are up); a roslaunch replaces the block's
previous one, as a user stops one launch before the next. The other commands must exit 0 within a minute, and a
service call must not answer `success: False`. Between blocks everything is stopped.

Usage (in a sourced workspace): test_readme_ros_commands.py README.md
"""

import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile
import time

LONG_RUNNING = (
    re.compile(r"^roscore\b"),
    re.compile(r"^roslaunch\b"),
    re.compile(r"^rosrun rviz rviz\b"),
    re.compile(r"^rosrun tf tf_echo\b"),
    re.compile(r"^rosrun gafro_ros (inverse_kinematics_node|optimal_control_node|primitive_publisher)\b"),
    re.compile(r"^rosrun robot_state_publisher\b"),
)


def ros_blocks(readme):
    """The ```bash blocks between '## ROS' and the next level-2 heading, as lists of (line number, command)."""
    blocks, block, in_section, in_block = [], None, False, False
    with open(readme, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            if line.startswith("## "):
                in_section = line.strip() == "## ROS"
            if not in_section:
                continue
            if line.startswith("```bash"):
                in_block, block = True, []
            elif line.startswith("```") and in_block:
                in_block = False
                blocks.append(block)
            elif in_block and line.strip():
                # A trailing comment is the README's explanation, not part of the command.
                command = re.sub(r"\s+#\s.*$", "", line.rstrip("\n")).strip()
                if command and not command.startswith("#"):
                    block.append((number, command))
    return blocks


def wait_until(predicate, timeout):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(0.2)
    return False


def services():
    result = subprocess.run(["rosservice", "list"], capture_output=True, text=True, timeout=20)
    return result.stdout.split() if result.returncode == 0 else []


class Session:
    """One block's processes; stop() ends them all (their process groups)."""

    def __init__(self, directory):
        self.directory = directory
        self.background = []
        self.launch = None

    def start(self, command, output):
        process = subprocess.Popen(command, shell=True, cwd=self.directory, stdout=output, stderr=subprocess.STDOUT,
                                   start_new_session=True, executable="/bin/bash")
        self.background.append(process)
        return process

    @staticmethod
    def end(process):
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGINT)
            try:
                process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                os.killpg(process.pid, signal.SIGKILL)
                process.wait()

    def stop(self):
        for process in reversed(self.background):
            self.end(process)
        self.background = []
        self.launch = None


def run_block(block, directory, log):
    session = Session(directory)
    try:
        for number, command in block:
            where = f"README.md:{number}: {command}"
            background = command.endswith("&")
            command = command.rstrip("&").strip()
            output = open(os.path.join(log, f"line{number}.log"), "w")
            print(f"--- {command}", flush=True)
            if background or any(p.search(command) for p in LONG_RUNNING):
                if command.startswith("roslaunch") and session.launch is not None:
                    session.end(session.launch)
                    wait_until(lambda: "/solve_inverse_kinematics" not in services(), 10)
                process = session.start(command, output)
                if command.startswith("roslaunch"):
                    session.launch = process
                    # Up when the master answers and every node of the launch has started (its services are listed).
                    wait_until(lambda: process.poll() is not None or len(services()) > 2, 30)
                    time.sleep(1.5)
                elif command.startswith("roscore"):
                    wait_until(lambda: subprocess.run(["rosnode", "list"], capture_output=True).returncode == 0, 20)
                elif "tf_echo" not in command:
                    # A node that refuses its parameters ends within a second or two; rviz needs a little longer to load.
                    time.sleep(3 if "rviz" in command else 2)
                if process.poll() is not None:
                    raise RuntimeError(f"{where}: ended with exit code {process.returncode} (expected it to keep running); "
                                       f"its output:\n{open(output.name).read()[-3000:]}")
                if "tf_echo" in command and not wait_until(lambda: "Translation" in open(output.name).read(), 10):
                    raise RuntimeError(f"{where}: printed no transform; its output:\n{open(output.name).read()[-3000:]}")
            else:
                service = re.match(r"^rosservice call (\S+)", command)
                if service:
                    wait_until(lambda: service.group(1) in services(), 20)
                result = subprocess.run(command, shell=True, cwd=directory, capture_output=True, text=True, timeout=60,
                                        executable="/bin/bash")
                output.write(result.stdout + result.stderr)
                if result.returncode != 0:
                    raise RuntimeError(f"{where}: exit code {result.returncode}; its output:\n{(result.stdout + result.stderr)[-3000:]}")
                if "success: False" in result.stdout:
                    raise RuntimeError(f"{where}: the service answered success: False:\n{result.stdout[-3000:]}")
            output.close()
    finally:
        session.stop()
        # roslaunch's own master, if it started one, ends with it; a block's roscore ends with the session.
        wait_until(lambda: subprocess.run(["rosnode", "list"], capture_output=True).returncode != 0, 10)


def main():
    readme = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "README.md")
    repository = os.path.dirname(readme)
    blocks = ros_blocks(readme)
    if not blocks:
        sys.exit(f"{readme}: no ```bash block in its ROS section")
    directory = tempfile.mkdtemp(prefix="gafro_readme_")
    shutil.copy(os.path.join(repository, "gafro", "tests", "robots", "real", "nao.urdf"), os.path.join(directory, "robot.urdf"))
    xvfb = None
    if not os.environ.get("DISPLAY"):
        display = ":93"
        xvfb = subprocess.Popen(["Xvfb", display, "-screen", "0", "1280x1024x24", "-nolisten", "tcp"], stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL, start_new_session=True)
        os.environ["DISPLAY"] = display
        os.environ.setdefault("LIBGL_ALWAYS_SOFTWARE", "1")
    try:
        for k, block in enumerate(blocks, 1):
            started = time.monotonic()
            run_block(block, directory, directory)
            print(f"block {k} of {len(blocks)}: {len(block)} commands ran as written ({time.monotonic() - started:.1f} s)", flush=True)
    except RuntimeError as e:
        sys.exit(f"a README command failed: {e}\n(the logs of each command: {directory})")
    finally:
        if xvfb is not None:
            os.killpg(xvfb.pid, signal.SIGTERM)
    shutil.rmtree(directory, ignore_errors=True)


if __name__ == "__main__":
    main()
