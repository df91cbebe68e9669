extends SceneTree
# The per-frame cost of the addon in Godot: what a physics frame spends in KinematicMechanism.step()
# (drives set through GDScript, the library's solve, every link's global transform written) beside
# the library's own solve time for the same solves (the report's solve_time_ms), for delta19 alone
# and for 100 delta19 copies (each phase shifted by 2 pi j / 100) solved one by one or by a
# KinematicBatch in one call. bench/godot/run.sh runs it; the figures go to docs/performance.md.

const Mechanism = preload("res://addons/kinematic_joints/kinematic_mechanism.gd")
const Batch = preload("res://addons/kinematic_joints/kinematic_batch.gd")

const WARMUP := 200
const FRAMES := 2000
const BATCH_FRAMES := 300


func _initialize() -> void:
	var single = _delta("delta19", root)
	var frame_us := []
	var solve_us := []
	for k in range(WARMUP + FRAMES):
		single.drives = _drives(k, 0.0)
		var start := OS.get_ticks_usec()
		var report: Dictionary = single.step()
		var spent := OS.get_ticks_usec() - start
		if k >= WARMUP:
			frame_us.append(spent)
			solve_us.append(report["solve_time_ms"] * 1000.0)
	print("| delta19, one KinematicMechanism | %.1f | %.1f | %d frames |" % [_median(frame_us), _median(solve_us), FRAMES])

	var batch = Batch.new()
	batch.name = "batch"
	var copies := []
	for j in range(100):
		copies.append(_delta("copy_%d" % j, batch))
	root.add_child(batch)
	for threads in [1, 2]:
		batch.threads = threads
		frame_us = []
		for k in range(50 + BATCH_FRAMES):
			for j in range(100):
				copies[j].drives = _drives(k, TAU * j / 100.0)
			var start := OS.get_ticks_usec()
			var converged: int = batch.step()
			var spent := OS.get_ticks_usec() - start
			if converged != 100:
				printerr("FAIL: %d of 100 converged" % converged)
			if k >= 50:
				frame_us.append(spent)
		print("| 100 x delta19, KinematicBatch, %d thread(s) | %.0f | | %d frames |" % [threads, _median(frame_us), BATCH_FRAMES])
	frame_us = []
	solve_us = []
	for k in range(50 + BATCH_FRAMES):
		var start := OS.get_ticks_usec()
		var solved_us := 0.0
		for j in range(100):
			copies[j].drives = _drives(k, TAU * j / 100.0)
			solved_us += copies[j].step()["solve_time_ms"] * 1000.0
		var spent := OS.get_ticks_usec() - start
		if k >= 50:
			frame_us.append(spent)
			solve_us.append(solved_us)
	print("| 100 x delta19, 100 step() calls | %.0f | %.0f | %d frames |" % [_median(frame_us), _median(solve_us), BATCH_FRAMES])
	quit()


func _delta(name: String, parent: Node):
	var mechanism = Mechanism.new()
	mechanism.name = name
	mechanism.mechanism_file = "res://delta19.json"
	mechanism.solve_in_physics = false
	parent.add_child(mechanism)
	return mechanism


# The reference forward trajectory at step k (docs/reference-mechanisms.md), phase-shifted.
func _drives(k: int, phase: float) -> Array:
	var drives := []
	for i in range(3):
		drives.append(20.0 * sin(TAU * k / 200.0 + TAU * i / 3.0 + phase))
	drives.append(90.0 * sin(TAU * k / 400.0 + phase))
	return drives


func _median(values: Array) -> float:
	var sorted := values.duplicate()
	sorted.sort()
	return float(sorted[sorted.size() / 2])
