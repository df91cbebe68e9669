// The slice of UnityEngine's API the components use, only so mcs can type-check them here (Unity is not
// installed on our machines). Signatures follow Unity's; nothing in here is shipped or run.
namespace UnityEngine
{
    public struct Vector3
    {
        public float x, y, z;
        public Vector3(float x, float y, float z) { this.x = x; this.y = y; this.z = z; }
        public static Vector3 forward { get { return new Vector3(0, 0, 1); } }
    }
    public struct Quaternion
    {
        public float x, y, z, w;
        public Quaternion(float x, float y, float z, float w) { this.x = x; this.y = y; this.z = z; this.w = w; }
    }
    public enum HideFlags { None = 0, HideAndDontSave = 61 }
    public class Object
    {
        public string name;
        public HideFlags hideFlags;
        public int GetInstanceID() { return 0; }
    }
    public class Component : Object
    {
        public Transform transform;
        public GameObject gameObject;
        public T[] GetComponentsInChildren<T>() { return new T[0]; }
    }
    public class Transform : Component
    {
        public Vector3 position;
        public Quaternion rotation;
        public void SetPositionAndRotation(Vector3 p, Quaternion q) { position = p; rotation = q; }
    }
    public class GameObject : Object
    {
        public GameObject(string name) { this.name = name; }
        public T AddComponent<T>() where T : Component, new() { return new T(); }
    }
    public class Behaviour : Component { }
    public class MonoBehaviour : Behaviour { }
    public static class Debug
    {
        public static void Log(object message) { }
        public static void LogWarning(object message) { }
    }
    public class HeaderAttribute : System.Attribute { public HeaderAttribute(string header) { } }
    public class TooltipAttribute : System.Attribute { public TooltipAttribute(string tooltip) { } }
    public class DisallowMultipleComponent : System.Attribute { }
}
