# The two commands a newcomer needs: `make demo` and `make test`.
BUILD    ?= build
JOBS     ?= $(shell nproc)
CMAKE    ?= cmake
SYMREMESH = $(BUILD)/pipeline/symremesh

.PHONY: all bootstrap configure build demo test sanitize docs format clean

all: build

bootstrap:
	@scripts/bootstrap

configure: bootstrap
	@$(CMAKE) -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release > /dev/null

build: configure
	@$(CMAKE) --build $(BUILD) -j $(JOBS)

# The full pipeline on the embedded default model (a procedural, scan-like mask).
demo: build
	@mkdir -p out/demo
	$(SYMREMESH) generate mask -o out/demo/mask.ply --force
	$(SYMREMESH) run out/demo/mask.ply -o out/demo/result.ply --faces 1000 \
	    --planes-out out/demo/planes.json --report out/demo/report.json \
	    --proxy-map out/demo/proxies.ply --force
	@echo "demo: wrote out/demo/result.ply, out/demo/planes.json, out/demo/report.json"

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# Tests under AddressSanitizer + UndefinedBehaviorSanitizer, in their own build folder.
sanitize: bootstrap
	@$(CMAKE) -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSYMREMESH_SANITIZE=ON \
	    -DSYMREMESH_BUILD_BENCHMARKS=OFF > /dev/null
	@$(CMAKE) --build build-sanitize -j $(JOBS)
	@cd build-sanitize && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	    SYMREMESH_SANITIZE=1 ctest --output-on-failure -j $(JOBS)

docs: build
	@scripts/make-docs $(SYMREMESH)

format:
	@clang-format -i $$(git ls-files '*.h' '*.cpp')

clean:
	rm -rf $(BUILD) build-sanitize out
