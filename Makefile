# Modus: `make demo` serves the demo page, `make test` runs every test. Both install what is
# missing first (Debian packages, npm packages, the motion database) and can run alone.
SHELL := /bin/bash
PORT ?= 8080
JOBS ?= 2
export NODE_PATH := /usr/share/nodejs

NATIVE := build/native
SANITIZE := build/sanitize
WASM := build/wasm
WEB_PUBLIC := web/public
SCENES := $(wildcard assets/scenes/*.json)

.PHONY: all deps data native sanitize wasm web web-assets test test-native test-sanitize test-wasm test-cli \
        test-browser demo bench format clean

all: native wasm web

deps:
	@bash scripts/install-deps.sh

data: deps
	@node scripts/setup-data.mjs

native: deps
	@mkdir -p build
	@cmake -S . -B $(NATIVE) -DCMAKE_BUILD_TYPE=Release -DMODUS_CHECK_LAYERS=ON > $(NATIVE).configure.log 2>&1 || { mkdir -p build; cat $(NATIVE).configure.log; exit 1; }
	@cmake --build $(NATIVE) -j$(JOBS)

sanitize: deps
	@mkdir -p build
	@cmake -S . -B $(SANITIZE) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMODUS_SANITIZE=ON > $(SANITIZE).configure.log 2>&1 || { cat $(SANITIZE).configure.log; exit 1; }
	@cmake --build $(SANITIZE) -j$(JOBS)

wasm: deps
	@mkdir -p build
	@emcmake cmake -S . -B $(WASM) -DCMAKE_BUILD_TYPE=Release \
	  -DCMAKE_CROSSCOMPILING_EMULATOR="/usr/bin/node;--no-experimental-fetch" > $(WASM).configure.log 2>&1 || { cat $(WASM).configure.log; exit 1; }
	@cmake --build $(WASM) -j$(JOBS)

# What the page fetches at run time: the database manifest, its clips, its prebuilt motion
# graph (so that the page starts without rebuilding it) and the scenes.
web-assets: data native
	@mkdir -p $(WEB_PUBLIC)/mocap $(WEB_PUBLIC)/scenes
	@cp assets/mocap/cmu69.json $(WEB_PUBLIC)/mocap/manifest.json
	@cp data/mocap/cmu69/*.bvh $(WEB_PUBLIC)/mocap/
	@$(NATIVE)/modus graph --out $(WEB_PUBLIC)/mocap/graph.bin > /dev/null
	@cp $(SCENES) $(WEB_PUBLIC)/scenes/
	@node -e 'const fs=require("fs");fs.writeFileSync("$(WEB_PUBLIC)/scenes/index.json",JSON.stringify(process.argv.slice(1)))' \
	  $(basename $(notdir $(SCENES)))

web: wasm web-assets
	@cd web && npx vite build --logLevel warn

test: test-native test-sanitize test-wasm test-cli test-browser
	@echo "modus: all tests passed"

test-native: native data
	@cd $(NATIVE) && ctest --no-tests=error -j$(JOBS) --output-on-failure

test-sanitize: sanitize data
	@cd $(SANITIZE) && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --no-tests=error -j$(JOBS) --output-on-failure

test-wasm: wasm native data
	@node --test tests/wasm/

test-cli: native data
	@node --test tests/cli/

test-browser: web
	@cd web && node --test tests/

demo: web
	@echo "modus: serving the demo at http://127.0.0.1:$(PORT)/"
	@cd web && PORT=$(PORT) npx vite preview --host 127.0.0.1 --port $(PORT) --strictPort

# The benchmarks, with the RRT comparison against OMPL's RRTConnect: OMPL (Debian's
# libompl-dev) is a benchmark-only dependency, installed here first when missing, so that
# configuring build/native finds it.
bench: deps
	@dpkg-query -W -f='$${Status}' libompl-dev 2>/dev/null | grep -q "install ok installed" || { \
	  echo "modus: installing Debian packages: libompl-dev (benchmarks only)"; \
	  SUDO=""; [ "$$(id -u)" -eq 0 ] || SUDO="sudo"; \
	  $$SUDO apt-get update -q && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -q --no-install-recommends libompl-dev; }
	@$(MAKE) --no-print-directory native wasm data
	@node bench/run.mjs

format:
	@clang-format -i cpp/modus/*/*.[ch]pp cpp/cli/*.[ch]pp wasm/*.cpp tests/cpp/*.[ch]pp tests/cpp/*/*.cpp bench/*.[ch]pp

clean:
	rm -rf build web/dist web/generated $(WEB_PUBLIC)/mocap $(WEB_PUBLIC)/scenes
