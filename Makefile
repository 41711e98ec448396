# tauq — fixed-point motion-control firmware and its host tools.
# Plain GNU Make, out of tree in $(BUILD)/. `make help` lists the targets.

SHELL := bash
.SHELLFLAGS := -o pipefail -c
.DEFAULT_GOAL := all
.DELETE_ON_ERROR:
.SECONDARY:
.SUFFIXES:

BUILD ?= build
OUT ?= out
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
MAKEFLAGS += --no-builtin-rules -j$(JOBS) --output-sync=target

# ---------------------------------------------------------------------------
# Debian packages (make deps). Later subsystems add theirs here.
DEB_PACKAGES := g++ make python3 \
	gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib \
	qemu-system-arm libeigen3-dev libode-dev libcmocka-dev \
	liburdfdom-dev liborocos-kdl-dev libcli11-dev libyaml-cpp-dev \
	python3-matplotlib python3-numpy chromium \
	gdb-multiarch \
	clang libclang-rt-14-dev cppcheck clang-tidy valgrind \
	libbenchmark-dev \
	parallel slurm-wlm munge

DEPS_STAMP := $(BUILD)/.deps-ok

# ---------------------------------------------------------------------------
# Toolchains and flags
HOST_CXX ?= g++
ARM_CXX := arm-none-eabi-g++
ARM_NM := arm-none-eabi-nm
ARM_SIZE := arm-none-eabi-size
ARM_OBJCOPY := arm-none-eabi-objcopy
QEMU ?= qemu-system-arm

GEN := $(BUILD)/gen
INCLUDES := -Ifirmware -Ihal/include -Ihal -I. -I$(GEN) -isystem /usr/include/eigen3
WARN := -Wall -Wextra -Wshadow -Werror
# Firmware rules, on every build of firmware code (host or target).
FW_RULES := -fno-exceptions -fno-rtti -DEIGEN_NO_MALLOC -DEIGEN_DONT_VECTORIZE

HOST_CXXFLAGS := -std=c++17 -O2 -g $(WARN) $(INCLUDES)
# -O1: the sanitizers see the same faults; the model-heavy tests run 20x faster than at -O0.
ASAN_CXXFLAGS := -std=c++17 -O1 -g1 $(WARN) $(INCLUDES) \
	-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
ASAN_LDFLAGS := -fsanitize=address,undefined

ARM_ARCH := -mcpu=cortex-m3 -mthumb
ARM_CXXFLAGS := -std=c++17 -Os -g $(ARM_ARCH) $(WARN) $(INCLUDES) $(FW_RULES) \
	-DTAUQ_TARGET -DEIGEN_MAX_STATIC_ALIGN_BYTES=0 \
	-ffunction-sections -fdata-sections -fno-threadsafe-statics -fno-use-cxa-atexit \
	-fno-unwind-tables -fno-asynchronous-unwind-tables -fcallgraph-info=su
# A board's linker.ld INCLUDEs hal/cortex-m/sections.ld (found through -L).
ARM_LINK_FLAGS := $(ARM_ARCH) -nostartfiles -Lhal/cortex-m -Wl,--gc-sections --specs=nano.specs
ARM_LDFLAGS := $(ARM_LINK_FLAGS) -T hal/mps2-an385/linker.ld

# ---------------------------------------------------------------------------
# Sources
FW_SELFTEST_SRC := firmware/app/selftest.cpp firmware/app/text_out.cpp
SELFTEST_MAIN := firmware/app/selftest_main.cpp
HAL_SIL_SRC := hal/sil/sil_hal.cpp hal/sil/fake_plant.cpp
HAL_MOCK_SRC := hal/mock/hal_mock.cpp
# Cortex-M code every board shares (startup, faults, semihosting, SysTick, the lockstep HAL calls).
HAL_CORTEX_M_SRC := $(wildcard hal/cortex-m/*.cpp)
HAL_MPS2_SRC := $(wildcard hal/mps2-an385/*.cpp) $(HAL_CORTEX_M_SRC)
HAL_NETDUINO2_SRC := $(wildcard hal/netduino2/*.cpp) $(HAL_CORTEX_M_SRC)

PLANT_SRC := plant/urdf_chain.cpp
URDF_LIBS := -lurdfdom_model

FX_TABLES := $(GEN)/fx/tables.gen.hpp
SELFTEST_VECTORS := $(GEN)/app/selftest_vectors.gen.hpp
SELFTEST_MODEL_VECTORS := $(GEN)/app/selftest_model_vectors.gen.hpp
# Built-in robots: plant/robots/NAME.urdf -> constexpr tables for the image.
ROBOTS := rrr3 planar2 rprp4 omni3 iiwa14
ROBOT_TABLES := $(patsubst %,$(GEN)/robots/%.gen.hpp,$(ROBOTS))
GENERATED := $(FX_TABLES) $(SELFTEST_VECTORS) $(ROBOT_TABLES) $(SELFTEST_MODEL_VECTORS)

# Unit tests: tests/unit/test_NAME.cpp, linked with the objects listed in
# TEST_LINK_NAME (default: none besides the test itself).
UNIT_TESTS := $(patsubst tests/unit/%.cpp,%,$(wildcard tests/unit/test_*.cpp))
TEST_LINK_test_selftest := $(FW_SELFTEST_SRC) $(HAL_MOCK_SRC)
TEST_LINK_test_sil_hal := $(HAL_SIL_SRC)
TEST_LINK_test_no_alloc := $(FW_SELFTEST_SRC) $(HAL_MOCK_SRC)
# Wire protocol (firmware/proto): the codec and endpoint, and the endpoint's HAL link binding.
FW_PROTO_SRC := firmware/proto/cobs.cpp firmware/proto/frame.cpp firmware/proto/messages.cpp firmware/proto/endpoint.cpp \
	firmware/proto/endpoint_hal.cpp
FW_PROTO_CODEC_SRC := $(filter-out %/endpoint_hal.cpp,$(FW_PROTO_SRC))
TEST_LINK_test_proto_cobs := $(FW_PROTO_CODEC_SRC)
TEST_LINK_test_proto_frame := $(FW_PROTO_CODEC_SRC)
TEST_LINK_test_proto_fuzz := $(FW_PROTO_CODEC_SRC)
TEST_LINK_test_proto_endpoint := $(FW_PROTO_SRC)
# Hostile input: command frames through the endpoint into the application (FakePlant behind the SIL HAL).
TEST_LINK_test_hostile_commands := $(FW_PROTO_CODEC_SRC) $(HAL_SIL_SRC)
# The control loop of the image and of SIL (firmware/app/control_loop.hpp), over the HAL link.
TEST_LINK_test_control_loop := $(FW_PROTO_SRC) $(HAL_SIL_SRC)

# Tests of host-only code (the URDF loader, the KDL oracle): built with
# exceptions and linked with their libraries.
HOST_CODE_TESTS := test_urdf_chain test_model_closed_form test_model_kdl test_model_fixed test_robot_tables \
	test_model_dh test_model_ik test_traj_kdl
KDL_SUPPORT := tests/support/kdl_chain.cpp
TEST_LINK_test_urdf_chain := $(PLANT_SRC) $(KDL_SUPPORT)
TEST_LIBS_test_urdf_chain := $(URDF_LIBS) -lorocos-kdl
TEST_LINK_test_model_closed_form := $(PLANT_SRC)
TEST_LIBS_test_model_closed_form := $(URDF_LIBS)
TEST_LINK_test_model_kdl := $(PLANT_SRC) $(KDL_SUPPORT)
TEST_LIBS_test_model_kdl := $(URDF_LIBS) -lorocos-kdl
TEST_LINK_test_model_fixed := $(PLANT_SRC)
TEST_LIBS_test_model_fixed := $(URDF_LIBS)
TEST_LINK_test_robot_tables := $(PLANT_SRC)
TEST_LIBS_test_robot_tables := $(URDF_LIBS)
HOST_CODE_TESTS += test_number_format
TEST_LINK_test_number_format := $(PLANT_SRC)
TEST_LIBS_test_number_format := $(URDF_LIBS)
TEST_LINK_test_model_dh := $(PLANT_SRC)
TEST_LIBS_test_model_dh := $(URDF_LIBS)
TEST_LINK_test_model_ik := $(PLANT_SRC)
TEST_LIBS_test_model_ik := $(URDF_LIBS)
TEST_LIBS_test_traj_kdl := -lorocos-kdl
ODE_LIBS := -lode
PLANT_ODE_SRC := plant/plant.cpp plant/encoders.cpp plant/payload.cpp plant/perturbation.cpp plant/ode_plant.cpp plant/reference_plant.cpp \
	plant/plant_backend.cpp
HOST_CODE_TESTS += test_plant_ode test_plant_io
TEST_LINK_test_plant_ode := $(PLANT_SRC) $(PLANT_ODE_SRC)
TEST_LIBS_test_plant_ode := $(URDF_LIBS) $(ODE_LIBS)
TEST_LINK_test_plant_io := $(PLANT_SRC) $(PLANT_ODE_SRC)
TEST_LIBS_test_plant_io := $(URDF_LIBS) $(ODE_LIBS)
# Model mismatch (plant.perturb) against closed forms on both plants.
HOST_CODE_TESTS += test_plant_mismatch
TEST_LINK_test_plant_mismatch := $(PLANT_SRC) $(PLANT_ODE_SRC)
TEST_LIBS_test_plant_mismatch := $(URDF_LIBS) $(ODE_LIBS)
# The firmware application through the SIL HAL on the plant.
HOST_CODE_TESTS += test_app_loop
TEST_LINK_test_app_loop := $(PLANT_SRC) $(PLANT_ODE_SRC) $(HAL_SIL_SRC)
TEST_LIBS_test_app_loop := $(URDF_LIBS) $(ODE_LIBS)
# The safety supervisor: monitors, stop ramp, the application's stop categories.
HOST_CODE_TESTS += test_supervisor
TEST_LINK_test_supervisor := $(PLANT_SRC) $(HAL_SIL_SRC)
TEST_LIBS_test_supervisor := $(URDF_LIBS)
# One simulated hour of the firmware on the ODE plant (about a minute of wall time; not under ASan).
HOST_CODE_TESTS += test_soak
TEST_LINK_test_soak := $(PLANT_SRC) $(PLANT_ODE_SRC) $(HAL_SIL_SRC)
TEST_LIBS_test_soak := $(URDF_LIBS) $(ODE_LIBS)

# Scenarios (host/scenario/): YAML loader, validation and expect: bounds.
SCENARIO_SRC := $(wildcard host/scenario/*.cpp)
SCENARIO_LIBS := -lyaml-cpp
HOST_CODE_TESTS += test_scenario_loader
TEST_LINK_test_scenario_loader := $(SCENARIO_SRC) $(PLANT_SRC)
TEST_LIBS_test_scenario_loader := $(URDF_LIBS) $(SCENARIO_LIBS)

# SIL host side (host/sil/): run log, metrics, metrics.json; `tauq suite`.
SIL_HOST_SRC := $(wildcard host/sil/*.cpp)
HOST_CODE_TESTS += test_sil_metrics
TEST_LINK_test_sil_metrics := $(SIL_HOST_SRC) $(SCENARIO_SRC) $(PLANT_SRC)
TEST_LIBS_test_sil_metrics := $(URDF_LIBS) $(SCENARIO_LIBS)

# Identification (host/identify/; docs/identification.md): regressor, base parameters, excitation, least squares.
IDENTIFY_SRC := $(wildcard host/identify/*.cpp)
HOST_CODE_TESTS += test_identify
TEST_LINK_test_identify := $(IDENTIFY_SRC) $(PLANT_SRC) $(PLANT_ODE_SRC)
TEST_LIBS_test_identify := $(URDF_LIBS) $(ODE_LIBS) -lorocos-kdl

# Plots, replay and run report (host/report/, host/plot/; docs/plots.md): run-directory reader, link FK, the
# replay page, whose HTML template is embedded in tauq as a generated header.
REPORT_SRC := $(wildcard host/report/*.cpp)
REPLAY_TEMPLATE := $(GEN)/report/replay_template.gen.hpp
$(REPLAY_TEMPLATE): host/report/replay_template.html
	@mkdir -p $(@D)
	@{ echo '// Generated from $< by the Makefile: do not edit.'; echo '#pragma once'; \
	   echo 'constexpr char kReplayTemplate[] = R"tauq_html('; cat $<; echo ')tauq_html";'; } > $@.tmp && mv $@.tmp $@
$(BUILD)/host/host/report/replay_page.o: $(REPLAY_TEMPLATE)

# tauq command-line tool: host/tauq_main.cpp + one host/cli/<name>_command.cpp per subcommand (+ shared CLI helpers)
# Sweeps (host/sweep/, docs/sweeps.md): sweep files, deterministic planning, the planned directory.
SWEEP_SRC := $(wildcard host/sweep/*.cpp)
TAUQ_SRC := host/tauq_main.cpp $(wildcard host/cli/*.cpp) $(REPORT_SRC) $(SWEEP_SRC)
HOST_CODE_TESTS += test_sweep_plan
TEST_LINK_test_sweep_plan := $(SWEEP_SRC) $(SIL_HOST_SRC) $(SCENARIO_SRC) $(PLANT_SRC)
TEST_LIBS_test_sweep_plan := $(URDF_LIBS) $(SCENARIO_LIBS)
TAUQ := $(BUILD)/host/bin/tauq

TARGET_DIR := $(BUILD)/target/mps2-an385
# The second board (hal/netduino2, docs/hil.md "The netduino2 board"): STM32F205, Cortex-M3 like the MPS2.
NETDUINO2_DIR := $(BUILD)/target/netduino2
NETDUINO2_LDFLAGS := $(ARM_LINK_FLAGS) -T hal/netduino2/linker.ld
BOARDS := mps2-an385 netduino2
SELFTEST_ELF := $(TARGET_DIR)/tauq-selftest.elf
TRAP_ELF := $(TARGET_DIR)/tests/tauq-trap.elf
WATCHDOG_ELF := $(TARGET_DIR)/tests/tauq-watchdog.elf
HOST_SELFTEST := $(BUILD)/host/bin/tauq-selftest
GEN_PROTOCOL_DOC := $(BUILD)/host/bin/gen_protocol_doc

obj = $(patsubst %.cpp,$(1)/%.o,$(2))
HOST_TEST_BINS := $(addprefix $(BUILD)/host/tests/,$(UNIT_TESTS))
# Under ASan+UBSan: every test of firmware code and of the host's input
# parsers; not the host-only oracles and plant tests (URDF loader, KDL,
# ODE), which would double the build time for code that no target runs,
# and test_fx_eigen (Eigen numerics of q16: five minutes to compile each time).
ASAN_SKIP := test_urdf_chain test_model_closed_form test_model_kdl test_model_fixed test_robot_tables test_model_dh \
	test_model_ik test_traj_kdl test_plant_ode test_plant_io test_fx_eigen test_soak test_plant_mismatch test_number_format
ASAN_TESTS := $(filter-out $(ASAN_SKIP),$(UNIT_TESTS))
ASAN_TEST_BINS := $(addprefix $(BUILD)/asan/tests/,$(ASAN_TESTS))

# ---------------------------------------------------------------------------
.PHONY: all deps firmware test run clean help check-image size test-unit fx-report model-fx-report figures pil debug-target bench-target bench bench-traj-target

help:
	@echo "make deps      install the Debian packages tauq needs (idempotent)"
	@echo "make           host build: tools, self-test, unit tests"
	@echo "make firmware  cross-compiled Cortex-M3 image $(SELFTEST_ELF)"
	@echo "make test      build everything and run every test (unit, sanitizers, QEMU, link checks)"
	@echo "make run       firmware self-test (host and QEMU), then the SIL suite of host/scenarios; results in $(OUT)/"
	@echo "               and $(OUT)/report.html (figures, replays, comparisons)"
	@echo "make figures   key figures of $(OUT)/ into docs/figures/ (after make run)"
	@echo "make pil [BOARD=mps2-an385|netduino2]  every host/scenarios/*.yaml through PIL (the image in QEMU) on each board, tau_raw compared with SIL"
	@echo "make hil-bench [BOARD=netduino2]  HIL figures: two scenarios in real time against QEMU at 1000/500/250 Hz (docs/hil.md)"
	@echo "make qemu-uart-rate [BOARD=netduino2]  bytes per second QEMU's UART takes from the host (docs/hil.md)"
	@echo "make bench-target  instructions per control tick in QEMU per controller x robot x build -> $(BUILD)/bench/target.json"
	@echo "make bench-traj-target  instructions of a 7-joint plan from any state and of its sampling on the M3 (QEMU)"
	@echo "make debug-target [BOARD=netduino2] ROBOT=rrr3 [SCENARIO=file.yaml]  QEMU halted with a gdb server on :1234 (README)"
	@echo "make fx-report measured error of the fixed-point math (table of docs/fixed-point.md)"
	@echo "make traj-sweep  100,000 random jerk-limited moves from any state x 1, 3, 7 joints (double, Q16.16)"
	@echo "make model-fx-report  fixed-point vs double error of the model algorithms per robot"
	@echo "make fuzz      every libFuzzer target for FUZZ_SECONDS (default 60) each (tests/fuzz/README.md)"
	@echo "make lint      cppcheck + clang-tidy over firmware/ and hal/: zero findings"
	@echo "make valgrind  memcheck of one short tauq sil run ($(VALGRIND_SCENARIO))"
	@echo "make bench     host benchmarks (controllers, model vs KDL, SIL real-time factor) -> $(BUILD)/bench/bench.json, docs/performance.md"
	@echo "make clean     remove $(BUILD)/ and $(OUT)/"

deps:
	@host/tools/deps.sh install $(DEB_PACKAGES)
	@mkdir -p $(BUILD) && touch $(DEPS_STAMP)

# Every build checks the packages once per Makefile change and installs what
# is missing (or says exactly what is, when it cannot install).
$(DEPS_STAMP): Makefile host/tools/deps.sh
	@host/tools/deps.sh ensure $(DEB_PACKAGES)
	@mkdir -p $(@D) && touch $@

all: $(HOST_SELFTEST) $(TAUQ) $(HOST_TEST_BINS) $(BUILD)/compile_commands.json $(GEN_PROTOCOL_DOC)

firmware: $(SELFTEST_ELF) size

# ---------------------------------------------------------------------------
# Compile rules. Each also writes a compile_commands.json fragment.
define compile_rule
$(1)/%.o: %.cpp $(GENERATED) | $(DEPS_STAMP)
	@mkdir -p $$(@D)
	@printf '{"directory":"%s","file":"%s","command":"%s"},\n' "$$(CURDIR)" "$$<" \
		"$(2) $(3) -c $$< -o $$@" > $$@.json
	$(2) $(3) -MMD -MP -c $$< -o $$@
endef
$(eval $(call compile_rule,$(BUILD)/host,$(HOST_CXX),$(HOST_CXXFLAGS) $$(FW_FLAGS)))
$(eval $(call compile_rule,$(BUILD)/asan,$(HOST_CXX),$(ASAN_CXXFLAGS) $$(FW_FLAGS)))
$(eval $(call compile_rule,$(TARGET_DIR),$(ARM_CXX),$(ARM_CXXFLAGS)))
$(eval $(call compile_rule,$(NETDUINO2_DIR),$(ARM_CXX),$(ARM_CXXFLAGS)))

# Firmware, HAL and tests obey the firmware rules on the host too; host tools
# (host/, plant/) may use exceptions and the standard library freely.
$(BUILD)/host/firmware/%.o $(BUILD)/asan/firmware/%.o: FW_FLAGS := $(FW_RULES)
$(BUILD)/host/hal/%.o $(BUILD)/asan/hal/%.o: FW_FLAGS := $(FW_RULES)
$(BUILD)/host/tests/%.o $(BUILD)/asan/tests/%.o: FW_FLAGS := $(FW_RULES) -Itests
HOST_CODE_TEST_OBJS := $(foreach t,$(HOST_CODE_TESTS),$(BUILD)/host/tests/unit/$(t).o $(BUILD)/asan/tests/unit/$(t).o) \
	$(BUILD)/host/tests/support/kdl_chain.o $(BUILD)/asan/tests/support/kdl_chain.o \
	$(BUILD)/host/tests/tools/model_fx_report.o
$(HOST_CODE_TEST_OBJS): FW_FLAGS := -Itests

# ---------------------------------------------------------------------------
# Generated headers (host-computed constants; the firmware has no floating point)
$(BUILD)/host/bin/gen_fx_tables: host/tools/gen_fx_tables.cpp host/tools/generated_header.hpp | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(HOST_CXX) -std=c++17 -O2 $(WARN) $< -o $@

$(FX_TABLES): $(BUILD)/host/bin/gen_fx_tables
	@mkdir -p $(@D)
	$< $@

$(BUILD)/host/bin/gen_selftest_vectors: host/tools/gen_selftest_vectors.cpp host/tools/generated_header.hpp $(FX_TABLES) | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(HOST_CXX) -std=c++17 -O2 $(WARN) $(INCLUDES) $< -o $@

$(SELFTEST_VECTORS): $(BUILD)/host/bin/gen_selftest_vectors
	@mkdir -p $(@D)
	$< $@

# The robot-table generator links the URDF loader; built directly (not via
# the compile rule, whose objects all wait for the generated headers).
$(BUILD)/host/bin/gen_robot_params: host/tools/gen_robot_params.cpp $(PLANT_SRC) plant/urdf_chain.hpp firmware/fx/fixed.hpp firmware/model/chain_params.hpp | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(HOST_CXX) -std=c++17 -O2 $(WARN) $(INCLUDES) $(filter %.cpp,$^) $(URDF_LIBS) -o $@

$(GEN)/robots/%.gen.hpp: plant/robots/%.urdf $(BUILD)/host/bin/gen_robot_params
	@mkdir -p $(@D)
	$(BUILD)/host/bin/gen_robot_params $< $* $@

# Runs the firmware model code on the host: rebuilt when that code changes.
$(BUILD)/host/bin/gen_selftest_model_vectors: host/tools/gen_selftest_model_vectors.cpp host/tools/generated_header.hpp $(FX_TABLES) $(ROBOT_TABLES) \
		$(wildcard firmware/model/*.hpp firmware/fx/*.hpp firmware/traj/*.hpp) firmware/app/selftest_traj_cases.hpp | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(HOST_CXX) -std=c++17 -O2 $(WARN) $(INCLUDES) $(FW_RULES) $< -o $@

$(SELFTEST_MODEL_VECTORS): $(BUILD)/host/bin/gen_selftest_model_vectors
	@mkdir -p $(@D)
	$< $@

# ---------------------------------------------------------------------------
# Host programs
# The SIL runner (host/runner/): the firmware application, its protocol and the SIL HAL on the ODE plant.
RUNNER_SRC := $(wildcard host/runner/*.cpp) $(FW_PROTO_SRC) $(HAL_SIL_SRC) $(PLANT_ODE_SRC)
$(TAUQ): $(call obj,$(BUILD)/host,$(TAUQ_SRC) $(IDENTIFY_SRC) $(PLANT_SRC) $(SCENARIO_SRC) $(SIL_HOST_SRC) $(RUNNER_SRC))
	@mkdir -p $(@D)
	$(HOST_CXX) $^ $(URDF_LIBS) $(SCENARIO_LIBS) $(ODE_LIBS) -o $@

$(HOST_SELFTEST): $(call obj,$(BUILD)/host,$(SELFTEST_MAIN) $(FW_SELFTEST_SRC) $(HAL_SIL_SRC))
	@mkdir -p $(@D)
	$(HOST_CXX) $^ -o $@

.SECONDEXPANSION:
$(BUILD)/host/tests/%: $(BUILD)/host/tests/unit/%.o $$(call obj,$(BUILD)/host,$$(TEST_LINK_%))
	$(HOST_CXX) $^ $(TEST_LIBS_$*) -lcmocka -o $@

$(BUILD)/asan/tests/%: $(BUILD)/asan/tests/unit/%.o $$(call obj,$(BUILD)/asan,$$(TEST_LINK_%))
	$(HOST_CXX) $(ASAN_LDFLAGS) $^ $(TEST_LIBS_$*) -lcmocka -o $@

# docs/protocol.md's parameter-block tables, from the codec's item tables (firmware/proto/*_items.hpp).
$(GEN_PROTOCOL_DOC): host/tools/gen_protocol_doc.cpp $(wildcard firmware/proto/*.hpp) | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(HOST_CXX) -std=c++17 -O2 $(WARN) $(INCLUDES) $< -o $@
.PHONY: protocol-doc
protocol-doc: $(GEN_PROTOCOL_DOC)
	@tests/tools/protocol_doc.sh $< docs/protocol.md --write

FX_REPORT := $(BUILD)/host/bin/fx_error_report
$(FX_REPORT): $(BUILD)/host/tests/tools/fx_error_report.o
	$(HOST_CXX) $^ -o $@

fx-report: $(FX_REPORT)
	@$<

# 100,000 random moves from any state for 1, 3 and 7 joints, in double and Q16.16 (docs/trajectories.md; minutes).
.PHONY: traj-sweep
traj-sweep: $(BUILD)/host/tests/test_traj_state
	TAUQ_TRAJ_CASES=100000 $<

MODEL_FX_REPORT := $(BUILD)/host/bin/model_fx_report
$(MODEL_FX_REPORT): $(BUILD)/host/tests/tools/model_fx_report.o $(call obj,$(BUILD)/host,$(PLANT_SRC))
	$(HOST_CXX) $^ $(URDF_LIBS) -o $@

model-fx-report: $(MODEL_FX_REPORT)
	@$<

# The firmware's EE position against double's along a logged iiwa14 run (docs/fixed-point.md, "What limits double").
FK_ALONG_LOG := $(BUILD)/host/bin/fk_along_log
$(FK_ALONG_LOG): $(BUILD)/host/tests/tools/fk_along_log.o
	$(HOST_CXX) $^ -o $@

.PHONY: fk-along-log
fk-along-log: $(FK_ALONG_LOG)

# ---------------------------------------------------------------------------
# Target image
# The target images leave out the online references (app/online_trajectories.hpp) until they fit
# 64 KiB of flash: about 9.3 KB more (rrr3 64,470 -> 73,698 B, iiwa14 68,542 -> 78,030 B with them,
# docs/trajectories.md). `make TARGET_ONLINE_TRAJ=` keeps them.
TARGET_ONLINE_TRAJ ?= -DTAUQ_ONLINE_TRAJ=0
$(SELFTEST_ELF): $(call obj,$(TARGET_DIR),$(SELFTEST_MAIN) $(FW_SELFTEST_SRC) $(HAL_MPS2_SRC)) hal/mps2-an385/linker.ld hal/cortex-m/sections.ld
	$(ARM_CXX) $(ARM_LDFLAGS) -Wl,-Map=$(@:.elf=.map) $(filter %.o,$^) -o $@
	$(ARM_OBJCOPY) -O binary $@ $(@:.elf=.bin)

$(TRAP_ELF): $(call obj,$(TARGET_DIR),tests/target/trap_main.cpp $(HAL_MPS2_SRC)) hal/mps2-an385/linker.ld hal/cortex-m/sections.ld
	$(ARM_CXX) $(ARM_LDFLAGS) $(filter %.o,$^) -o $@
$(WATCHDOG_ELF): $(call obj,$(TARGET_DIR),tests/target/watchdog_main.cpp $(HAL_MPS2_SRC)) hal/mps2-an385/linker.ld hal/cortex-m/sections.ld
	$(ARM_CXX) $(ARM_LDFLAGS) $(filter %.o,$^) -o $@

# Control images for processor-in-the-loop (docs/pil.md): per built-in robot,
# the Application<q16, N> of firmware/app on the board, lockstep over UART0.
CONTROL_MAIN := firmware/app/control_main.cpp
CONTROL_ELFS := $(patsubst %,$(TARGET_DIR)/%/tauq-fw.elf,$(ROBOTS))
CONTROL_OBJS := $(call obj,$(TARGET_DIR),$(FW_PROTO_SRC) $(HAL_MPS2_SRC))
firmware: $(CONTROL_ELFS)  # (the rule above is read before CONTROL_ELFS is set)
# The board's RAM is 16 KiB: the control images reserve this much of it for
# the stack (linker symbol _min_stack_size); check:target.budget holds it
# against each image's worst-case call path (docs/performance.md, "Budget").
CONTROL_STACK_RESERVE := 4608
# Each object's call graph with its stack frames (-fcallgraph-info=su), which
# check:target.budget reads; made with the object (an older object has none).
CONTROL_CIS := $(CONTROL_OBJS:.o=.ci)
$(TARGET_DIR)/%.ci: %.cpp $(GENERATED) | $(DEPS_STAMP)
	$(ARM_CXX) $(ARM_CXXFLAGS) -MMD -MP -c $< -o $(@:.ci=.o)

# The board's header (firmware/app/boards/), for control_main.cpp.
board_header = -DTAUQ_BOARD_HEADER='"app/boards/$(1).hpp"'
$(TARGET_DIR)/%/control_main.o $(TARGET_DIR)/%/control_main.ci: $(CONTROL_MAIN) $(GENERATED) | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(ARM_CXX) $(ARM_CXXFLAGS) $(call board_header,mps2_an385) -DTAUQ_ROBOT=$* $(TARGET_ONLINE_TRAJ) -fstack-usage -MMD -MP \
		-c $< -o $(TARGET_DIR)/$*/control_main.o

$(TARGET_DIR)/%/tauq-fw.elf: $(TARGET_DIR)/%/control_main.o $(CONTROL_OBJS) $(TARGET_DIR)/%/control_main.ci $(CONTROL_CIS) \
		hal/mps2-an385/linker.ld hal/cortex-m/sections.ld
	$(ARM_CXX) $(ARM_LDFLAGS) -Wl,--defsym=_min_stack_size=$(CONTROL_STACK_RESERVE) -Wl,-Map=$(@:.elf=.map) \
		$(filter %.o,$^) -o $@
	$(ARM_OBJCOPY) -O binary $@ $(@:.elf=.bin)
	@tests/target/check_image_symbols.sh $(ARM_NM) $@

# The same control images on the netduino2 (hal/netduino2).
NETDUINO2_ELFS := $(patsubst %,$(NETDUINO2_DIR)/%/tauq-fw.elf,$(ROBOTS))
NETDUINO2_OBJS := $(call obj,$(NETDUINO2_DIR),$(FW_PROTO_SRC) $(HAL_NETDUINO2_SRC))
NETDUINO2_TRAP_ELF := $(NETDUINO2_DIR)/tests/tauq-trap.elf
NETDUINO2_SELFTEST_ELF := $(NETDUINO2_DIR)/tauq-selftest.elf
firmware: $(NETDUINO2_ELFS) $(NETDUINO2_SELFTEST_ELF)
NETDUINO2_CIS := $(NETDUINO2_OBJS:.o=.ci)
# Its own stack reserve: its worst-case path is 152 B shallower than the MPS2's (no
# watchdog NMI), and its RAM holds USART1's 512 B receive ring (iiwa14: 16,208 of 16,384 B).
NETDUINO2_STACK_RESERVE := 4096
$(NETDUINO2_DIR)/%.ci: %.cpp $(GENERATED) | $(DEPS_STAMP)
	$(ARM_CXX) $(ARM_CXXFLAGS) -MMD -MP -c $< -o $(@:.ci=.o)
$(NETDUINO2_DIR)/%/control_main.o $(NETDUINO2_DIR)/%/control_main.ci: $(CONTROL_MAIN) $(GENERATED) | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(ARM_CXX) $(ARM_CXXFLAGS) $(call board_header,netduino2) -DTAUQ_ROBOT=$* $(TARGET_ONLINE_TRAJ) -fstack-usage -MMD -MP \
		-c $< -o $(NETDUINO2_DIR)/$*/control_main.o
$(NETDUINO2_DIR)/%/tauq-fw.elf: $(NETDUINO2_DIR)/%/control_main.o $(NETDUINO2_OBJS) $(NETDUINO2_DIR)/%/control_main.ci $(NETDUINO2_CIS) \
		hal/netduino2/linker.ld hal/cortex-m/sections.ld
	$(ARM_CXX) $(NETDUINO2_LDFLAGS) -Wl,--defsym=_min_stack_size=$(NETDUINO2_STACK_RESERVE) -Wl,-Map=$(@:.elf=.map) \
		$(filter %.o,$^) -o $@
	$(ARM_OBJCOPY) -O binary $@ $(@:.elf=.bin)
	@tests/target/check_image_symbols.sh $(ARM_NM) $@
$(NETDUINO2_TRAP_ELF): $(call obj,$(NETDUINO2_DIR),tests/target/trap_main.cpp $(HAL_NETDUINO2_SRC)) hal/netduino2/linker.ld hal/cortex-m/sections.ld
	$(ARM_CXX) $(NETDUINO2_LDFLAGS) $(filter %.o,$^) -o $@
$(NETDUINO2_SELFTEST_ELF): $(call obj,$(NETDUINO2_DIR),$(SELFTEST_MAIN) $(FW_SELFTEST_SRC) $(HAL_NETDUINO2_SRC)) hal/netduino2/linker.ld \
		hal/cortex-m/sections.ld
	$(ARM_CXX) $(NETDUINO2_LDFLAGS) -Wl,-Map=$(@:.elf=.map) $(filter %.o,$^) -o $@

# PIL (docs/pil.md): every scenario through the image and compared with SIL.
PIL_COMPARE := tests/target/pil_vs_sil.sh
# make test: the first second of these three (about 90 s of CI on a loaded 2-core machine; docs/pil.md).
PIL_TEST_SCENARIOS := host/scenarios/rrr3_js_full.yaml host/scenarios/omni3_js_id.yaml host/scenarios/iiwa14_os_circle_trap.yaml
# Faults through the link: an encoder dropout (SENSOR status bit) and a lost drive, bit-exact with SIL.
PIL_FAULT_SCENARIOS := host/scenarios/faults/rrr3_encoder_dropout.yaml host/scenarios/faults/rrr3_torque_loss.yaml
# make test on netduino2: a 3- and a 7-joint scenario, briefly (the board's own check; the mps2 ones cover the rest).
PIL_NETDUINO2_TEST_SCENARIOS := host/scenarios/rrr3_js_full.yaml host/scenarios/iiwa14_os_circle_trap.yaml
PIL_NETDUINO2_TEST_DURATION := 0.2
# PIL_DURATION=S: PIL runs only the first S seconds of each (QEMU takes ~10 ms per tick).
PIL_DURATION ?=
# BOARD=B: only that board (default: every one of BOARDS); results in $(OUT)/pil/<board>/.
BOARD ?=
PIL_BOARDS := $(or $(BOARD),$(BOARDS))
pil: $(TAUQ) $(CONTROL_ELFS) $(NETDUINO2_ELFS)
	@status=0; for b in $(PIL_BOARDS); do echo "== PIL on $$b -> $(OUT)/pil/$$b/"; \
		TAUQ=$(CURDIR)/$(TAUQ) $(PIL_COMPARE) --board $$b $(if $(PIL_DURATION),--duration $(PIL_DURATION)) \
			--out $(OUT)/pil/$$b host/scenarios/*.yaml || status=1; \
	done; exit $$status

# HIL figures (docs/hil.md), not in CI: two seeds whole-duration at 1000, 500
# and 250 Hz through `tauq hil --qemu-board <board>` (BOARD=netduino2; default mps2-an385),
# against SIL; results in $(OUT)/hil-bench/<board>/.
.PHONY: hil-bench
HIL_BOARD := $(or $(BOARD),mps2-an385)
hil-bench: $(TAUQ) $(CONTROL_ELFS) $(NETDUINO2_ELFS)
	@/usr/bin/python3 tests/target/hil_bench.py $(CURDIR)/$(TAUQ) $(OUT)/hil-bench/$(HIL_BOARD) --board $(HIL_BOARD)

# The ceiling of HIL's host -> firmware stream: what QEMU's UART model takes
# from a pty per second on this machine now (docs/hil.md).
.PHONY: qemu-uart-rate
qemu-uart-rate: $(TARGET_DIR)/rrr3/tauq-fw.elf $(NETDUINO2_DIR)/rrr3/tauq-fw.elf
	@/usr/bin/python3 tests/target/qemu_uart_rate.py $(BUILD)/target/$(HIL_BOARD)/rrr3/tauq-fw.elf --board $(HIL_BOARD)

# QEMU halted with a gdb server on localhost:1234. With SCENARIO, `tauq pil`
# drives the image once gdb continues; without, UART0 is on stdio and
# GDB_PORT picks the port (on a shared machine 1234 may be taken).
# BOARD=netduino2 debugs that board's image (default mps2-an385).
ROBOT ?= rrr3
GDB_PORT ?= 1234
DEBUG_BOARD := $(or $(BOARD),mps2-an385)
debug-target: $(BUILD)/target/$(DEBUG_BOARD)/$(ROBOT)/tauq-fw.elf $(if $(SCENARIO),$(TAUQ))
	@echo "attach: gdb-multiarch $< -ex 'target remote localhost:$(if $(SCENARIO),1234,$(GDB_PORT))'"
ifneq ($(SCENARIO),)
	$(TAUQ) pil $(SCENARIO) --board $(DEBUG_BOARD) --gdb --image $< -o $(OUT)/debug/$(DEBUG_BOARD)/$(ROBOT)
else
	$(QEMU) -M $(DEBUG_BOARD) -nographic -monitor none -semihosting-config enable=on,target=native \
		-icount shift=0 -serial stdio -kernel $< -gdb tcp:localhost:$(GDB_PORT) -S
endif

# Target cost (make bench-target, docs/performance.md "Target cost"): bench
# builds of the control image per robot that has scenarios -- fixed point on
# the M3, float on the M3 (soft float) and on the M4F (mps2-an386, hard
# float) -- each tick measured with SysTick under -icount.
BENCH_ROBOTS := rrr3 planar2 omni3 iiwa14
TARGET_BENCH_DIR := $(BUILD)/target/bench
M4F_DIR := $(BUILD)/target/mps2-an386
ARM_M4F_ARCH := -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
ARM_M4F_CXXFLAGS := $(filter-out $(ARM_ARCH),$(ARM_CXXFLAGS)) $(ARM_M4F_ARCH)
ARM_M4F_LDFLAGS := $(filter-out $(ARM_ARCH),$(ARM_LDFLAGS)) $(ARM_M4F_ARCH)
$(eval $(call compile_rule,$(M4F_DIR),$(ARM_CXX),$(ARM_M4F_CXXFLAGS)))
BENCH_BUILDS := m3-fixed m3-float m4f-float
BENCH_ELFS := $(foreach b,$(BENCH_BUILDS),$(patsubst %,$(TARGET_BENCH_DIR)/$(b)/%/tauq-fw.elf,$(BENCH_ROBOTS)))

$(TARGET_BENCH_DIR)/m3-fixed/%/control_main.o: $(CONTROL_MAIN) $(GENERATED) | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(ARM_CXX) $(ARM_CXXFLAGS) $(call board_header,mps2_an385) -DTAUQ_ROBOT=$* $(TARGET_ONLINE_TRAJ) -DTAUQ_BENCH -fstack-usage -MMD -MP -c $< -o $@
$(TARGET_BENCH_DIR)/m3-float/%/control_main.o: $(CONTROL_MAIN) $(GENERATED) | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(ARM_CXX) $(ARM_CXXFLAGS) $(call board_header,mps2_an385) -DTAUQ_ROBOT=$* $(TARGET_ONLINE_TRAJ) -DTAUQ_BENCH -DTAUQ_SCALAR=float -fstack-usage -MMD -MP -c $< -o $@
$(TARGET_BENCH_DIR)/m4f-float/%/control_main.o: $(CONTROL_MAIN) $(GENERATED) | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(ARM_CXX) $(ARM_M4F_CXXFLAGS) $(call board_header,mps2_an385) -DTAUQ_ROBOT=$* $(TARGET_ONLINE_TRAJ) -DTAUQ_BENCH -DTAUQ_SCALAR=float -fstack-usage -MMD -MP -c $< -o $@

$(TARGET_BENCH_DIR)/m3-%/tauq-fw.elf: $(TARGET_BENCH_DIR)/m3-%/control_main.o $(CONTROL_OBJS) hal/mps2-an385/linker.ld hal/cortex-m/sections.ld
	$(ARM_CXX) $(ARM_LDFLAGS) -Wl,-Map=$(@:.elf=.map) $(filter %.o,$^) -o $@
$(TARGET_BENCH_DIR)/m4f-float/%/tauq-fw.elf: $(TARGET_BENCH_DIR)/m4f-float/%/control_main.o \
		$(call obj,$(M4F_DIR),$(FW_PROTO_SRC) $(HAL_MPS2_SRC)) hal/mps2-an385/linker.ld hal/cortex-m/sections.ld
	$(ARM_CXX) $(ARM_M4F_LDFLAGS) -Wl,-Map=$(@:.elf=.map) $(filter %.o,$^) -o $@

# netduino2: the fixed-point build only (its ticks timed with SysTick, against the M3 of mps2-an385).
NETDUINO2_BENCH_ELFS := $(patsubst %,$(TARGET_BENCH_DIR)/netduino2-m3-fixed/%/tauq-fw.elf,$(BENCH_ROBOTS))
BENCH_ELFS += $(NETDUINO2_BENCH_ELFS)
$(TARGET_BENCH_DIR)/netduino2-m3-fixed/%/control_main.o: $(CONTROL_MAIN) $(GENERATED) | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(ARM_CXX) $(ARM_CXXFLAGS) $(call board_header,netduino2) -DTAUQ_ROBOT=$* $(TARGET_ONLINE_TRAJ) -DTAUQ_BENCH -fstack-usage -MMD -MP -c $< -o $@
$(TARGET_BENCH_DIR)/netduino2-m3-fixed/%/tauq-fw.elf: $(TARGET_BENCH_DIR)/netduino2-m3-fixed/%/control_main.o $(NETDUINO2_OBJS) \
		hal/netduino2/linker.ld hal/cortex-m/sections.ld
	$(ARM_CXX) $(NETDUINO2_LDFLAGS) -Wl,-Map=$(@:.elf=.map) $(filter %.o,$^) -o $@

BENCH_TARGET_JSON := $(BUILD)/bench/target.json
bench-target: $(TAUQ) $(BENCH_ELFS) $(CONTROL_ELFS) $(NETDUINO2_ELFS)
	@/usr/bin/python3 tests/target/bench_target.py --tauq $(TAUQ) --bench-dir $(TARGET_BENCH_DIR) \
		--images $(BUILD)/target --size $(ARM_SIZE) --robots "$(BENCH_ROBOTS)" --out $(BENCH_TARGET_JSON)

# Cost on the M3 of the planner from any state (docs/trajectories.md): 7-joint
# plans of test_traj_state's random set and sampling, instructions under -icount;
# and the floor, the rest-to-rest plan and the planner's primitives, in an image
# of its own (their instantiations would move -Os's inlining in the plan's).
TRAJ_BENCH_ELF := $(TARGET_BENCH_DIR)/tauq-traj-bench.elf
TRAJ_FLOOR_ELF := $(TARGET_BENCH_DIR)/tauq-traj-floor.elf
$(TARGET_BENCH_DIR)/traj_%_main.o: tests/target/traj_%_main.cpp $(GENERATED) | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(ARM_CXX) $(ARM_CXXFLAGS) -Itests -MMD -MP -c $< -o $@
$(TARGET_BENCH_DIR)/tauq-traj-%.elf: $(TARGET_BENCH_DIR)/traj_%_main.o \
		$(call obj,$(TARGET_DIR),firmware/app/text_out.cpp $(HAL_MPS2_SRC)) hal/mps2-an385/linker.ld
	$(ARM_CXX) $(ARM_LDFLAGS) $(filter %.o,$^) -o $@
bench-traj-target: $(TRAJ_BENCH_ELF) $(TRAJ_FLOOR_ELF)
	@tests/target/bench_traj.sh $(TRAJ_BENCH_ELF) $(TRAJ_FLOOR_ELF)

size: $(SELFTEST_ELF)
	@$(ARM_SIZE) $<

# No heap, no exceptions, no soft float in the fixed-point image.
check-image: $(SELFTEST_ELF)
	tests/target/check_image_symbols.sh $(ARM_NM) $<

# ---------------------------------------------------------------------------
# compile_commands.json for clangd: the host tree, then target-only files.
$(BUILD)/compile_commands.json: $(HOST_SELFTEST) $(TAUQ) $(HOST_TEST_BINS)
	@{ echo '['; cat $$(find $(BUILD)/host $(TARGET_DIR) $(NETDUINO2_DIR) -name '*.o.json' 2>/dev/null) | sed '$$ s/,$$//'; echo ']'; } > $@

# ---------------------------------------------------------------------------
# Fuzzing (libFuzzer; clang with ASan + UBSan): tests/fuzz/fuzz_TARGET.cpp,
# seed corpora in tests/fuzz/corpus/TARGET/, work dirs in $(FUZZ_DIR)/TARGET.
# `make fuzz` runs every target FUZZ_SECONDS; `make test` runs the command
# path, scenario and URDF loaders FUZZ_TEST_SECONDS each. tests/fuzz/README.md.
FUZZ_CXX ?= clang++
FUZZ_SECONDS ?= 60
FUZZ_TEST_SECONDS ?= 20
FUZZ_DIR := $(BUILD)/fuzz
FUZZ_CXXFLAGS := -std=c++17 -O1 -g $(WARN) $(INCLUDES) -Itests -fsanitize=fuzzer,address,undefined \
	-fno-sanitize-recover=all -fno-omit-frame-pointer
FUZZ_TARGETS := frame command scenario urdf
FUZZ_TEST_TARGETS := command scenario urdf
FUZZ_SRC_frame := tests/fuzz/fuzz_frame.cpp firmware/proto/cobs.cpp firmware/proto/frame.cpp firmware/proto/messages.cpp
FUZZ_FLAGS_frame := $(FW_RULES)
FUZZ_SRC_command := tests/fuzz/fuzz_command.cpp $(FW_PROTO_SRC) $(HAL_SIL_SRC)
FUZZ_FLAGS_command := $(FW_RULES)
FUZZ_SRC_scenario := tests/fuzz/fuzz_scenario.cpp $(SCENARIO_SRC) $(PLANT_SRC)
FUZZ_LIBS_scenario := $(SCENARIO_LIBS) $(URDF_LIBS)
FUZZ_SRC_urdf := tests/fuzz/fuzz_urdf.cpp $(PLANT_SRC)
FUZZ_LIBS_urdf := $(URDF_LIBS) -lconsole_bridge
FUZZ_HEADERS := $(wildcard firmware/*/*.hpp hal/*/*.hpp hal/include/tauq/hal/*.hpp host/scenario/*.hpp plant/*.hpp \
	host/runner/mailbox_backend.hpp \
	tests/support/*.hpp)
FUZZ_BINS := $(addprefix $(FUZZ_DIR)/fuzz_,$(FUZZ_TARGETS))

# One clang++ line per target (a few sources each): rebuilt when any source or header changes.
$(FUZZ_DIR)/fuzz_%: $$(FUZZ_SRC_%) $(FUZZ_HEADERS) $(GENERATED) | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(FUZZ_CXX) $(FUZZ_CXXFLAGS) $(FUZZ_FLAGS_$*) $(FUZZ_SRC_$*) $(FUZZ_LIBS_$*) -o $@

.PHONY: fuzz fuzz-build
fuzz-build: $(FUZZ_BINS)

fuzz: $(FUZZ_BINS)
	@for t in $(FUZZ_TARGETS); do \
		tests/fuzz/run_fuzz.sh $(FUZZ_DIR)/fuzz_$$t tests/fuzz/corpus/$$t $(FUZZ_SECONDS) $(FUZZ_DIR)/$$t || exit 1; \
	done

FUZZ_TEST_ENTRIES := $(foreach t,$(FUZZ_TEST_TARGETS),\
	check:fuzz.$(t):"tests/fuzz/run_fuzz.sh $(FUZZ_DIR)/fuzz_$(t) tests/fuzz/corpus/$(t) $(FUZZ_TEST_SECONDS) $(FUZZ_DIR)/test-$(t)")

# ---------------------------------------------------------------------------
# Static analysis of firmware/ and hal/ (cppcheck + clang-tidy, .clang-tidy and
# tests/lint/cppcheck-suppressions.txt): zero findings. And a valgrind memcheck
# of one short SIL run (3 s of rrr3), clean: no errors, no definite or indirect leaks.
VALGRIND_SCENARIO ?= host/scenarios/rrr3_js_full.yaml
VALGRIND_CMD = valgrind --tool=memcheck --error-exitcode=3 --leak-check=full --errors-for-leak-kinds=definite,indirect \
	-q $(TAUQ) sil $(VALGRIND_SCENARIO) -o $(BUILD)/valgrind/sil
.PHONY: lint valgrind
lint: $(GENERATED)
	tests/lint/run_lint.sh $(GEN)

valgrind: $(TAUQ)
	@mkdir -p $(BUILD)/valgrind
	$(VALGRIND_CMD)

# Benchmarks (issue 11). `make bench`: per-update cost of every controller and
# of the application tick (double, float, Q16.16), the model against Orocos
# KDL, the SIL loop's parts and its real-time factor -> $(BENCH_DIR)/bench.json
# and the tables of docs/performance.md. Host build flags (-O2); never part of
# `make test` (that runs one tiny case and the report's own checks).
BENCH_DIR := $(BUILD)/bench
BENCH := $(BENCH_DIR)/tauq_bench
# Firmware code under the firmware rules; KDL and the plant are host code.
BENCH_FW_SRC := tests/bench/bench_controllers_double.cpp tests/bench/bench_controllers_float.cpp \
	tests/bench/bench_controllers_fixed.cpp tests/bench/bench_model.cpp tests/bench/bench_app_tick.cpp
BENCH_HOST_SRC := tests/bench/bench_kdl.cpp tests/bench/bench_sil_parts.cpp
$(call obj,$(BUILD)/host,$(BENCH_HOST_SRC)): FW_FLAGS := -Itests
BENCH_LIBS := $(URDF_LIBS) $(ODE_LIBS) -lorocos-kdl -lbenchmark_main -lbenchmark -lpthread
$(BENCH): $(call obj,$(BUILD)/host,$(BENCH_FW_SRC) $(BENCH_HOST_SRC) $(KDL_SUPPORT) $(PLANT_SRC) $(PLANT_ODE_SRC) \
		$(HAL_SIL_SRC) $(FW_PROTO_SRC) host/sil/run_log.cpp)
	@mkdir -p $(@D)
	$(HOST_CXX) $^ $(BENCH_LIBS) -o $@

# Medians of BENCH_REPS repetitions (each at least BENCH_MIN_TIME s) of every
# case matching BENCH_FILTER; BENCH_SIL_RUNS runs of each SIL scenario, fixed
# and double, interleaved so a burst of load on the machine hits all alike.
BENCH_REPS ?= 7
BENCH_MIN_TIME ?= 0.05
BENCH_FILTER ?= .
BENCH_SIL_RUNS ?= 5
BENCH_SIL_SCENARIOS := rrr3_js_full omni3_js_id iiwa14_os_circle_trap
BENCH_REPORT := host/tools/bench_report.py

bench: $(BENCH) $(TAUQ)
	@mkdir -p $(BENCH_DIR)
	@uptime > $(BENCH_DIR)/load-start.txt
	$(BENCH) --benchmark_filter='$(BENCH_FILTER)' --benchmark_repetitions=$(BENCH_REPS) \
		--benchmark_min_time=$(BENCH_MIN_TIME) --benchmark_report_aggregates_only=true \
		--benchmark_out=$(BENCH_DIR)/gbench.json --benchmark_out_format=json
	@rm -rf $(BENCH_DIR)/sil && mkdir -p $(BENCH_DIR)/sil
	@echo "== SIL: $(BENCH_SIL_SCENARIOS) x fixed, double x ODE, reference plant x $(BENCH_SIL_RUNS) runs -> $(BENCH_DIR)/sil/"
	@for i in $$(seq $(BENCH_SIL_RUNS)); do for s in $(BENCH_SIL_SCENARIOS); do for sc in fixed double; do \
		$(TAUQ) sil host/scenarios/$$s.yaml --scalar $$sc -o $(BENCH_DIR)/sil/$$s.$$sc.$$i > /dev/null; \
		rc=$$?; [ $$rc -le 1 ] || { echo "tauq sil $$s --scalar $$sc failed ($$rc)"; exit 1; }; \
		$(TAUQ) sil host/scenarios/$$s.yaml --scalar $$sc --plant reference -o $(BENCH_DIR)/sil/$$s.$$sc.reference.$$i > /dev/null; \
		rc=$$?; [ $$rc -le 1 ] || { echo "tauq sil $$s --scalar $$sc --plant reference failed ($$rc)"; exit 1; }; done; done; done
	@python3 $(BENCH_REPORT) --gbench $(BENCH_DIR)/gbench.json --sil $(BENCH_DIR)/sil --target $(BENCH_DIR)/target.json \
		--load "$$(cat $(BENCH_DIR)/load-start.txt)" --load "$$(uptime)" --out $(BENCH_DIR)/bench.json --doc docs/performance.md

# The sweep engine's overhead and memory per run (issue 23; docs/sweeps.md "Engine overhead"):
# SWEEP_OVERHEAD_RUNS iiwa14 runs through `tauq sweep run --local -j SWEEP_OVERHEAD_JOBS`. Not in make test.
SWEEP_OVERHEAD_RUNS ?= 1000
SWEEP_OVERHEAD_JOBS ?= 2
.PHONY: sweep-overhead
sweep-overhead: $(TAUQ)
	tests/bench/sweep_overhead.sh $(TAUQ) $(BUILD)/sweep-overhead $(SWEEP_OVERHEAD_RUNS) $(SWEEP_OVERHEAD_JOBS)

# ---------------------------------------------------------------------------
TEST_ENTRIES := \
	$(foreach t,$(UNIT_TESTS),cmocka:$(t):$(BUILD)/host/tests/$(t)) \
	$(foreach t,$(ASAN_TESTS),cmocka:asan.$(t):$(BUILD)/asan/tests/$(t)) \
	check:selftest.sil:$(HOST_SELFTEST) \
	check:cli.tauq_model:"TAUQ=$(CURDIR)/$(TAUQ) tests/cli/test_tauq_model.sh" \
	check:cli.tauq_traj:"TAUQ=$(CURDIR)/$(TAUQ) tests/cli/test_tauq_traj.sh" \
	check:cli.tauq_gains:"TAUQ=$(CURDIR)/$(TAUQ) tests/cli/test_tauq_gains.sh" \
	check:cli.tauq_identify:"TAUQ=$(CURDIR)/$(TAUQ) tests/cli/test_tauq_identify.sh" \
	check:cli.tauq_scenario:"TAUQ=$(CURDIR)/$(TAUQ) tests/cli/test_tauq_scenario.sh" \
	check:cli.tauq_suite:"TAUQ=$(CURDIR)/$(TAUQ) tests/cli/test_tauq_suite.sh" \
	check:cli.tauq_sil:"TAUQ=$(CURDIR)/$(TAUQ) tests/cli/test_tauq_sil.sh" \
	check:cli.tauq_mismatch:"TAUQ=$(CURDIR)/$(TAUQ) tests/cli/test_tauq_mismatch.sh" \
	check:cli.tauq_sweep:"TAUQ=$(CURDIR)/$(TAUQ) tests/cli/test_tauq_sweep.sh" \
	check:cli.tauq_sweep_resume:"TAUQ=$(CURDIR)/$(TAUQ) tests/cli/test_tauq_sweep_resume.sh" \
	check:cli.tauq_sweep_slurm:"TAUQ=$(CURDIR)/$(TAUQ) tests/cli/test_tauq_sweep_slurm.sh" \
	check:seed.suite:"TAUQ=$(CURDIR)/$(TAUQ) tests/scenarios/test_seed_suite.sh" \
	check:scenario.online:"TAUQ=$(CURDIR)/$(TAUQ) tests/scenarios/test_online_suite.sh" \
	check:safety.fault_matrix:"TAUQ=$(CURDIR)/$(TAUQ) tests/safety/test_fault_matrix.sh" \
	check:safety.link_faults:"TAUQ=$(CURDIR)/$(TAUQ) tests/safety/test_link_faults.sh" \
	check:cli.tauq_plot:"TAUQ=$(CURDIR)/$(TAUQ) tests/cli/test_tauq_plot.sh" \
	check:cli.tauq_replay:"TAUQ=$(CURDIR)/$(TAUQ) tests/cli/test_tauq_replay.sh" \
	check:cli.tauq_pil:"TAUQ=$(CURDIR)/$(TAUQ) tests/cli/test_tauq_pil.sh" \
	check:cli.tauq_hil:"TAUQ=$(CURDIR)/$(TAUQ) tests/cli/test_tauq_hil.sh" \
	check:selftest.qemu:"tests/target/run_qemu.sh $(SELFTEST_ELF) 60" \
	check:trap.qemu:"tests/target/expect_trap.sh $(TRAP_ELF)" \
	check:watchdog.qemu:"QEMU_EXTRA_ARGS='-icount shift=4' tests/target/expect_trap.sh $(WATCHDOG_ELF) 'kicked 20 times' 'watchdog: the main loop stopped kicking; power stage off, brake on'" \
	check:image.symbols:"tests/target/check_image_symbols.sh $(ARM_NM) $(SELFTEST_ELF)" \
	$(foreach r,$(ROBOTS),check:image.symbols.$(r):"tests/target/check_image_symbols.sh $(ARM_NM) $(TARGET_DIR)/$(r)/tauq-fw.elf") \
	check:pil.bitexact:"TAUQ=$(CURDIR)/$(TAUQ) $(PIL_COMPARE) --duration 1 $(PIL_TEST_SCENARIOS)" \
	check:pil.faults:"TAUQ=$(CURDIR)/$(TAUQ) $(PIL_COMPARE) $(PIL_FAULT_SCENARIOS)" \
	check:selftest.qemu.netduino2:"QEMU_MACHINE=netduino2 tests/target/run_qemu.sh $(NETDUINO2_SELFTEST_ELF) 60" \
	check:trap.qemu.netduino2:"QEMU_MACHINE=netduino2 tests/target/expect_trap.sh $(NETDUINO2_TRAP_ELF)" \
	check:image.symbols.netduino2:"tests/target/check_image_symbols.sh $(ARM_NM) $(NETDUINO2_SELFTEST_ELF)" \
	$(foreach r,$(ROBOTS),check:image.symbols.netduino2.$(r):"tests/target/check_image_symbols.sh $(ARM_NM) $(NETDUINO2_DIR)/$(r)/tauq-fw.elf") \
	check:pil.bitexact.netduino2:"TAUQ=$(CURDIR)/$(TAUQ) $(PIL_COMPARE) --board netduino2 --duration $(PIL_NETDUINO2_TEST_DURATION) $(PIL_NETDUINO2_TEST_SCENARIOS)" \
	check:cli.hostile_files:"TAUQ=$(CURDIR)/$(TAUQ) tests/cli/test_tauq_hostile_files.sh" \
	$(FUZZ_TEST_ENTRIES) \
	check:lint:"tests/lint/run_lint.sh $(GEN)" \
	check:valgrind.sil:"$(VALGRIND_CMD)" \
	check:bench.report:"python3 tests/bench/test_bench_report.py" \
	check:protocol.doc:"tests/tools/protocol_doc.sh $(GEN_PROTOCOL_DOC) docs/protocol.md" \
	check:target.budget:"tests/target/check_budget.py --size $(ARM_SIZE) --nm $(ARM_NM) $(CONTROL_ELFS) $(NETDUINO2_ELFS)"

test: all $(ASAN_TEST_BINS) firmware $(TRAP_ELF) $(WATCHDOG_ELF) $(NETDUINO2_TRAP_ELF) $(FUZZ_BINS)
	@TEST_LOG_DIR=$(BUILD)/test-logs tests/run_suite.sh $(TEST_ENTRIES)

test-unit: $(HOST_TEST_BINS)
	@tests/run_suite.sh $(foreach t,$(UNIT_TESTS),cmocka:$(t):$(BUILD)/host/tests/$(t))

run: $(HOST_SELFTEST) $(SELFTEST_ELF) $(TAUQ)
	@mkdir -p $(OUT)/selftest
	@echo "== firmware self-test on the host (SIL HAL) -> $(OUT)/selftest/sil.txt"
	@$(HOST_SELFTEST) | tee $(OUT)/selftest/sil.txt
	@echo "== firmware self-test in QEMU mps2-an385 -> $(OUT)/selftest/qemu.txt"
	@tests/target/run_qemu.sh $(SELFTEST_ELF) 60 | tee $(OUT)/selftest/qemu.txt
	@echo "== SIL suite: every host/scenarios/*.yaml -> $(OUT)/<scenario>/, $(OUT)/summary.md"
	@status=0; $(TAUQ) suite host/scenarios -o $(OUT) || status=$$?; \
	if [ $$status -le 1 ]; then \
		echo "== run report: figures, replays, comparisons -> $(OUT)/report.html"; \
		$(TAUQ) report $(OUT) || exit $$?; \
	fi; exit $$status

# Key figures for docs/ (docs/plots.md lists them) from the runs in $(OUT)/ (after make run).
figures: $(TAUQ)
	host/plot/key_figures.sh $(TAUQ) $(OUT) docs/figures

# Identification seed experiments (issue 24, docs/identification.md): excitation runs, tauq identify, the
# identified URDFs of host/scenarios/identify/, and the (a) no friction / (b) identified / (c) exact comparisons.
.PHONY: identify-seeds
identify-seeds: $(TAUQ)
	TAUQ=$(CURDIR)/$(TAUQ) OUT=$(OUT)/identify host/tools/identify_seeds.sh

clean:
	rm -rf $(BUILD) $(OUT)

-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
