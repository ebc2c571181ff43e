# The two commands of the README: `make demo` and `make test`. Both start with `make setup`,
# which is idempotent: on a fresh Debian 12 machine (root) it installs everything; a rerun
# only checks and exits in a second or two.
SHELL := /bin/bash
.ONESHELL:
.SHELLFLAGS := -eu -o pipefail -c

VENV := .venv
PY := $(VENV)/bin/python
WS := build/ws
PIP_VERSION := 25.3
SETUPTOOLS_VERSION := 80.9.0

ROS_DEBS := python3-venv python3-rospy python3-rosmaster python3-roslaunch python3-rosservice \
  python3-rostopic python3-rosnode python3-rosparam python3-rosmsg python3-rostest \
  python3-std-msgs python3-std-srvs ros-std-msgs rosbash catkin ros-message-generation \
  python3-actionlib python3-actionlib-msgs python3-catkin-pkg ros-actionlib-msgs libactionlib-msgs-dev \
  ros-message-runtime libstd-msgs-dev espeak-ng

# Runs a command with the venv first on PATH and the catkin workspace sourced.
ROS_ENV = source $(VENV)/bin/activate && set +u && source $(WS)/devel/setup.bash && set -u && \
  export ROS_HOSTNAME=localhost &&

.PHONY: setup debs demo test test-unit bench clean

setup: debs $(VENV)/.installed $(WS)/devel/setup.bash

debs:
	@missing=$$(for p in $(ROS_DEBS); do \
	  dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q "install ok installed" || echo $$p; done)
	if [ -n "$$missing" ]; then
	  echo "installing Debian packages:" $$missing
	  export DEBIAN_FRONTEND=noninteractive
	  apt-get update -q
	  apt-get install -y -q --no-install-recommends $$missing
	fi

$(PY):
	/usr/bin/python3 -m venv --system-site-packages $(VENV)

$(VENV)/.installed: $(PY) requirements.txt requirements-smach.txt setup.py
	$(PY) -m pip install -q --upgrade pip==$(PIP_VERSION) setuptools==$(SETUPTOOLS_VERSION) wheel==0.45.1
	$(PY) -m pip install -q -r requirements.txt
	# A real ROS install's smach (on PYTHONPATH) wins; the standalone fork only fills the gap.
	$(PY) -c "import smach" 2>/dev/null || $(PY) -m pip install -q -r requirements-smach.txt
	$(PY) -m pip install -q --no-deps --no-build-isolation -e .
	touch $@

$(WS)/devel/setup.bash: $(VENV)/.installed package.xml CMakeLists.txt $(wildcard msg/*.msg srv/*.srv action/*.action scripts/*)
	mkdir -p $(WS)/src
	ln -sfn ../../.. $(WS)/src/robot_nlu
	source $(VENV)/bin/activate
	(cd $(WS) && catkin_make -DPYTHON_EXECUTABLE=$(CURDIR)/$(PY) -DCATKIN_ENABLE_TESTING=OFF >/dev/null) \
	  || { echo "catkin_make failed; rerun: cd $(WS) && catkin_make"; exit 1; }
	touch $@

demo: setup
	$(ROS_ENV) $(PY) -m robot_nlu demo

test: setup
	$(ROS_ENV) $(PY) -m pytest test

bench: setup
	$(ROS_ENV) $(PY) -m robot_nlu bench latency --model models/gpsr
	$(ROS_ENV) $(PY) -m robot_nlu bench ros --model models/gpsr

test-unit: setup
	$(PY) -m pytest test --ignore=test/ros

clean:
	rm -rf $(VENV) build
