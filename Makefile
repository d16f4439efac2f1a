# Thin wrapper over CMake: `make run` and `make test` are the two commands in README.md.
BUILD_DIR  ?= build
ASAN_DIR   ?= build-asan
JOBS       ?= 2
CONFIG     ?= data/experiments/quick.yaml

# Debian 12 packages the project builds, tests and plots with.
DEB_PACKAGES := cmake g++ make pkg-config \
	libode-dev libompl-dev libfcl-dev libccd-dev libeigen3-dev \
	libboost-test-dev liburdfdom-dev libyaml-cpp-dev libcli11-dev \
	gnuplot-nox ompl-demos

.PHONY: deps build test run asan clean

# Idempotent: dpkg says what is missing; apt-get runs only when something is.
deps:
	@missing=""; for p in $(DEB_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing:$$missing"; \
	  export DEBIAN_FRONTEND=noninteractive; \
	  apt-get update -qq && apt-get install -y -qq --no-install-recommends $$missing; \
	fi

build: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

run: build
	./$(BUILD_DIR)/bin/skillseq scene --seed 1
	./$(BUILD_DIR)/bin/skillseq sim --seed 1 --steps 5000

asan: deps
	cmake -S . -B $(ASAN_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSKILLSEQ_SANITIZE=ON
	cmake --build $(ASAN_DIR) -j $(JOBS)
	cd $(ASAN_DIR) && ctest --output-on-failure -j $(JOBS)

clean:
	rm -rf $(BUILD_DIR) $(ASAN_DIR)
