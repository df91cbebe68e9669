// The slice of UnityEngine's API the components use, so that mcs can type-check them here and the
// Mono tests (tests/unity/UnityRuntimeTests.cs) can run their plain logic (Unity is not installed on
// our machines). Signatures follow Unity's; GameObjects hold their components and Transforms their
// children, so that GetComponentsInChildren finds what a scene would. Nothing in here is shipped.
using System.Collections.Generic;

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
        public static Quaternion identity { get { return new Quaternion(0, 0, 0, 1); } }
    }
    public enum HideFlags { None = 0, HideAndDontSave = 61 }
    public class Object
    {
        private static int nextId = 1;
        private readonly int id = nextId++;
        public string name;
        public HideFlags hideFlags;
        public int GetInstanceID() { return id; }
    }
    public class Component : Object
    {
        public Transform transform;
        public GameObject gameObject;
        public T[] GetComponentsInChildren<T>()
        {
            var found = new List<T>();
            transform.Collect(found);
            return found.ToArray();
        }
    }
    public class Transform : Component
    {
        public Vector3 position;
        public Quaternion rotation = Quaternion.identity;
        private readonly List<Transform> children = new List<Transform>();
        public Transform parent { get; private set; }
        public void SetParent(Transform newParent)
        {
            if (parent != null) parent.children.Remove(this);
            parent = newParent;
            if (newParent != null) newParent.children.Add(this);
        }
        public void SetPositionAndRotation(Vector3 p, Quaternion q) { position = p; rotation = q; }
        internal void Collect<T>(List<T> found)
        {
            foreach (Component c in gameObject.Components)
                if (c is T) found.Add((T)(object)c);
            foreach (Transform child in children) child.Collect(found);
        }
    }
    public class GameObject : Object
    {
        internal readonly List<Component> Components = new List<Component>();
        public Transform transform;
        public GameObject(string name)
        {
            this.name = name;
            transform = new Transform { name = name, gameObject = this };
            transform.transform = transform;
        }
        public T AddComponent<T>() where T : Component, new()
        {
            T c = new T();
            c.name = name;
            c.gameObject = this;
            c.transform = transform;
            Components.Add(c);
            return c;
        }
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
