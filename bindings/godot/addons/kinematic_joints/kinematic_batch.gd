tool
extends Node
class_name KinematicBatch, "res://addons/kinematic_joints/icons/batch.svg"
# Solves every KinematicMechanism among its children in one call of the library per physics frame
# (kj_solve_batch: bit-identical for any thread count), instead of one call each.

export var threads := 0 # 0: as many as the machine has

var _mechanisms := []
var _natives := []


func _ready() -> void:
	if Engine.editor_hint:
		return
	for child in get_children():
		if child.has_method("is_kinematic_mechanism"):
			child.solve_in_physics = false
			_mechanisms.append(child)


func _physics_process(_delta: float) -> void:
	if not Engine.editor_hint:
		step()


# One frame for all: drives set, one batch solve, links moved. Returns how many converged.
func step() -> int:
	_natives.clear()
	var ready := []
	for mechanism in _mechanisms:
		if mechanism.built and mechanism.prepare_solve():
			ready.append(mechanism)
			_natives.append(mechanism.native)
	if ready.empty():
		return 0
	var converged = ready[0].native.solve_batch(_natives, threads)
	if converged == null:
		push_error("KinematicBatch %s: %s" % [name, ready[0].native.last_error()])
		return 0
	var count := 0
	for i in range(ready.size()):
		var solved: Dictionary = ready[i].finish_solve(ready[i].native.last_report())
		if solved.get("converged", false):
			count += 1
	return count
