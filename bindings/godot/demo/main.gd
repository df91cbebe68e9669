extends Spatial
# Drives the demo's two mechanisms: the Delta robot's three motors along the reference trajectory
# (20 degrees about their middle, a third of a turn apart, and the tool turning 90 degrees each way)
# and the Strandbeest's crank at half a turn per second. With "--frames=N" after "--" on the command
# line it quits after N frames and prints how many converged (the addon's tests run it so).

onready var delta = $Delta
onready var strandbeest = $Strandbeest
var frame := 0
var frames_to_run := -1
var converged := {"Delta": 0, "Strandbeest": 0}


func _ready() -> void:
	for argument in OS.get_cmdline_args():
		if argument.begins_with("--frames="):
			frames_to_run = int(argument.split("=")[1])


func _physics_process(_delta: float) -> void:
	# The mechanisms solve in their own _physics_process, after this one (they are later children).
	if frames_to_run >= 0 and frame >= frames_to_run:
		_quit_with_summary()
		return
	var drives := []
	for i in range(3):
		drives.append(20.0 * sin(TAU * frame / 200.0 + TAU * i / 3.0))
	drives.append(90.0 * sin(TAU * frame / 400.0))
	delta.drives = drives
	strandbeest.joint_drives["joint_crossbar_crank"] = 3.0 * frame
	if frame > 0:
		for mechanism in [delta, strandbeest]:
			if mechanism.converged:
				converged[mechanism.name] += 1
	frame += 1


# Frames 1 .. N-1 counted (frame 0 has no solve before it).
func _quit_with_summary() -> void:
	var failures := 0
	for name in converged:
		failures += frames_to_run - 1 - converged[name]
	print("demo: %d frames, Delta converged on %d, Strandbeest on %d, %d failures" % [frames_to_run, converged["Delta"],
			converged["Strandbeest"], failures])
	get_tree().quit(1 if failures > 0 else 0)
	frames_to_run = -1
