# The two commands a newcomer needs: `make demo` and `make test`.
BUILD    ?= build
JOBS     ?= $(shell nproc)
CMAKE    ?= cmake
SYMREMESH = $(BUILD)/pipeline/symremesh
# make fuzz: the libFuzzer targets of the readers, FUZZ_SECONDS each (docs/fuzzing.md).
FUZZ_BUILD   ?= build-fuzz
FUZZ_SECONDS ?= 300
FUZZ_TARGETS ?= obj ply off stl gltf planes
FUZZ_FLAGS   ?= --coverage

.PHONY: all bootstrap configure build demo test sanitize fuzz docs format clean blender-addon

all: build

bootstrap:
	@scripts/bootstrap

configure: bootstrap
	@$(CMAKE) -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release > /dev/null

build: configure
	@$(CMAKE) --build $(BUILD) -j $(JOBS)

# The full pipeline on the embedded default model (a procedural, scan-like mask). Builds only the
# CLI and its libraries, so a fresh clone gets to its first result without compiling the tests.
demo: configure
	@$(CMAKE) --build $(BUILD) -j $(JOBS) --target symremesh
	@mkdir -p out/demo
	$(SYMREMESH) generate mask -o out/demo/mask.ply --force
	$(SYMREMESH) run out/demo/mask.ply -o out/demo/result.ply --faces 1000 \
	    --planes-out out/demo/planes.json --report out/demo/report.json \
	    --proxy-map out/demo/proxies.ply --force
	$(SYMREMESH) render out/demo/mask.ply out/demo/result.ply -o out/demo/result.png --force
	@echo "demo: wrote out/demo/result.ply, out/demo/planes.json, out/demo/report.json, out/demo/result.png"

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The Blender add-on as an installable zip, the compiled Python module bundled (docs/blender.md).
blender-addon: build
	@scripts/make-blender-addon $(BUILD) $(BUILD)/symmetric_remesh.zip

# Tests under AddressSanitizer + UndefinedBehaviorSanitizer, in their own build folder.
sanitize: bootstrap
	@$(CMAKE) -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSYMREMESH_SANITIZE=ON \
	    -DSYMREMESH_BUILD_BENCHMARKS=OFF > /dev/null
	@$(CMAKE) --build build-sanitize -j $(JOBS)
	@cd build-sanitize && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	    SYMREMESH_SANITIZE=1 ctest --output-on-failure -j $(JOBS)

# Every reader and the planes file under libFuzzer with ASan + UBSan, built with clang in its own
# folder, FUZZ_SECONDS per target one after the other, then the coverage each corpus reaches.
# The corpus grows in $(FUZZ_BUILD)/tests/fuzz/corpus; findings land in .../artifacts.
fuzz:
	@scripts/bootstrap fuzz
	@$(CMAKE) -S . -B $(FUZZ_BUILD) -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	    -DSYMREMESH_FUZZ=ON -DSYMREMESH_BUILD_TESTS=OFF -DSYMREMESH_BUILD_BENCHMARKS=OFF > /dev/null
	@$(CMAKE) --build $(FUZZ_BUILD) -j $(JOBS) --target symremesh_fuzzers
	@tests/fuzz/run $(FUZZ_FLAGS) $(FUZZ_BUILD) $(FUZZ_SECONDS) $(FUZZ_TARGETS)

docs: build
	@scripts/make-docs $(SYMREMESH)

format:
	@clang-format -i $$(git ls-files '*.h' '*.cpp')

clean:
	rm -rf $(BUILD) build-sanitize $(FUZZ_BUILD) out
