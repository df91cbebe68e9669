// Editor changes to a mechanism as Unity Undo steps: the component, its joints and its links'
// Transforms are recorded, the change runs, and the mechanism's native state after it is kept in the
// component (KinematicMechanism.editorState), so that Undo and Redo restore it exactly.
using UnityEditor;
using UnityEngine;

namespace KinematicJoints.Unity.Editor
{
    [InitializeOnLoad]
    public static class EditorActions
    {
        static EditorActions()
        {
            Undo.undoRedoPerformed += () =>
            {
                foreach (KinematicMechanism m in Object.FindObjectsOfType<KinematicMechanism>()) m.OnUndoRedo();
            };
        }

        public static void Change(KinematicMechanism m, string what, System.Action change)
        {
            Undo.RecordObject(m, what);
            foreach (KinematicJoint j in m.GetComponentsInChildren<KinematicJoint>())
            {
                Undo.RecordObject(j, what);
                if (j.bodyA != null) Undo.RecordObject(j.bodyA, what);
                if (j.bodyB != null) Undo.RecordObject(j.bodyB, what);
            }
            change();
            m.RecordEditorState();
        }

        public static void SolveNow(KinematicMechanism m) { Change(m, "Solve Now", m.SolveNow); }

        // A drive's slider moved: the drive set and the mechanism solved, one Undo step.
        public static void Jog(KinematicMechanism m, KinematicJoint joint, float value)
        {
            Change(m, "Jog " + joint.name, () =>
            {
                joint.driveValue = value;
                m.SolveNow();
            });
        }
    }
}
