// The slice of UnityEditor's API the package's Editor/ scripts use, so that mcs can type-check them
// here (tests/CMakeLists.txt, unity_editor_compile). Signatures follow Unity's; nothing runs, nothing
// is shipped. The editor's logic (Undo through the snapshot, the gizmos' mapping) is in the runtime
// and the binding, where the Mono tests run it.
using UnityEngine;

namespace UnityEditor
{
    public class CustomEditor : System.Attribute { public CustomEditor(System.Type inspectedType) { } }
    public class InitializeOnLoadAttribute : System.Attribute { }
    public class Editor
    {
        public Object target;
        public virtual void OnInspectorGUI() { }
        public bool DrawDefaultInspector() { return false; }
    }
    public enum MessageType { None, Info, Warning, Error }
    public static class EditorStyles
    {
        public static GUIStyle boldLabel = new GUIStyle();
    }
    public static class EditorGUILayout
    {
        public static void Space() { }
        public static void LabelField(string label, string text) { }
        public static void LabelField(string label, GUIStyle style) { }
        public static void HelpBox(string message, MessageType type) { }
        public static float Slider(string label, float value, float left, float right) { return value; }
        public static float FloatField(string label, float value) { return value; }
        public static int IntField(string label, int value) { return value; }
        public static bool Toggle(string label, bool value) { return value; }
        public static Vector3 Vector3Field(string label, Vector3 value) { return value; }
        public static System.Enum EnumPopup(string label, System.Enum selected) { return selected; }
        public static Object ObjectField(string label, Object obj, System.Type objType, bool allowSceneObjects) { return obj; }
    }
    public static class EditorGUI
    {
        public static void BeginChangeCheck() { }
        public static bool EndChangeCheck() { return false; }
    }
    public static class Selection
    {
        public static Object activeObject;
    }
    public static class Undo
    {
        public delegate void UndoRedoCallback();
        public static UndoRedoCallback undoRedoPerformed;
        public static void RecordObject(Object objectToUndo, string name) { }
    }
}
