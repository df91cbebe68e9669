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
        public static Vector3 zero { get { return new Vector3(0, 0, 0); } }
        public static Vector3 operator +(Vector3 a, Vector3 b) { return new Vector3(a.x + b.x, a.y + b.y, a.z + b.z); }
        public static Vector3 operator -(Vector3 a, Vector3 b) { return new Vector3(a.x - b.x, a.y - b.y, a.z - b.z); }
        public static Vector3 operator *(Vector3 a, float d) { return new Vector3(a.x * d, a.y * d, a.z * d); }
        public float magnitude { get { return (float)System.Math.Sqrt(x * x + y * y + z * z); } }
    }
    public struct Quaternion
    {
        public float x, y, z, w;
        public Quaternion(float x, float y, float z, float w) { this.x = x; this.y = y; this.z = z; this.w = w; }
        public static Quaternion identity { get { return new Quaternion(0, 0, 0, 1); } }
        public static Quaternion operator *(Quaternion a, Quaternion b)
        {
            return new Quaternion(a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
                                  a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z);
        }
        public static Vector3 operator *(Quaternion q, Vector3 v)
        {
            // v + 2 w (u x v) + 2 u x (u x v), u the vector part
            float cx = q.y * v.z - q.z * v.y, cy = q.z * v.x - q.x * v.z, cz = q.x * v.y - q.y * v.x;
            return new Vector3(v.x + 2 * (q.w * cx + q.y * cz - q.z * cy), v.y + 2 * (q.w * cy + q.z * cx - q.x * cz),
                               v.z + 2 * (q.w * cz + q.x * cy - q.y * cx));
        }
        public static Quaternion Inverse(Quaternion q) { return new Quaternion(-q.x, -q.y, -q.z, q.w); }
        public static Quaternion AngleAxis(float degrees, Vector3 axis)
        {
            double half = degrees * System.Math.PI / 360.0, n = axis.magnitude, s = System.Math.Sin(half) / n;
            return new Quaternion((float)(axis.x * s), (float)(axis.y * s), (float)(axis.z * s), (float)System.Math.Cos(half));
        }
    }
    public enum HideFlags { None = 0, HideAndDontSave = 61 }
    public class Object
    {
        private static int nextId = 1;
        private readonly int id = nextId++;
        public string name;
        public HideFlags hideFlags;
        public int GetInstanceID() { return id; }
        public static T[] FindObjectsOfType<T>() where T : Object { return new T[0]; }
    }
    public class Component : Object
    {
        public Transform transform;
        public GameObject gameObject;
        public T GetComponent<T>() where T : class
        {
            foreach (Component c in gameObject.Components)
                if (c is T) return (T)(object)c;
            return null;
        }
        public T GetComponentInParent<T>() where T : class
        {
            for (Transform up = transform; up != null; up = up.parent)
            {
                T found = up.GetComponent<T>();
                if (found != null) return found;
            }
            return null;
        }
        public T[] GetComponentsInChildren<T>()
        {
            var found = new List<T>();
            transform.Collect(found);
            return found.ToArray();
        }
    }
    // A Transform keeps its pose relative to its parent, as Unity's does: its world pose is the
    // parent's world pose times the local one, so moving a parent carries its children along.
    public class Transform : Component
    {
        public Vector3 localPosition;
        public Quaternion localRotation = Quaternion.identity;
        public Vector3 localScale = new Vector3(1, 1, 1);
        // Unity's is the product along the parents (for the tests' axis-aligned scales, exactly so).
        public Vector3 lossyScale
        {
            get
            {
                Vector3 up = parent == null ? new Vector3(1, 1, 1) : parent.lossyScale;
                return new Vector3(up.x * localScale.x, up.y * localScale.y, up.z * localScale.z);
            }
        }
        private readonly List<Transform> children = new List<Transform>();
        public Transform parent { get; private set; }
        public Vector3 position
        {
            get { return parent == null ? localPosition : parent.position + parent.rotation * localPosition; }
            set { localPosition = parent == null ? value : Quaternion.Inverse(parent.rotation) * (value - parent.position); }
        }
        public Quaternion rotation
        {
            get { return parent == null ? localRotation : parent.rotation * localRotation; }
            set { localRotation = parent == null ? value : Quaternion.Inverse(parent.rotation) * value; }
        }
        // As Unity's SetParent(parent): the world pose stays where it is.
        public void SetParent(Transform newParent)
        {
            Vector3 p = position;
            Quaternion q = rotation;
            if (parent != null) parent.children.Remove(this);
            parent = newParent;
            if (newParent != null) newParent.children.Add(this);
            position = p;
            rotation = q;
        }
        public void SetPositionAndRotation(Vector3 p, Quaternion q)
        {
            position = p;
            rotation = q;
        }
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
            // As Unity's editor does for a component added in edit mode (the tests' scenes are).
            System.Reflection.MethodInfo reset = typeof(T).GetMethod("Reset", System.Reflection.BindingFlags.Instance | System.Reflection.BindingFlags.NonPublic |
                                                                                  System.Reflection.BindingFlags.Public, null, System.Type.EmptyTypes, null);
            if (reset != null) reset.Invoke(c, null);
            return c;
        }
    }
    public class Behaviour : Component { }
    // A kinematic Rigidbody moves where MovePosition / MoveRotation put it at the next physics step;
    // here at once, and the calls are counted.
    public class Rigidbody : Component
    {
        public bool isKinematic;
        public int moves;
        public void MovePosition(Vector3 p) { transform.position = p; ++moves; }
        public void MoveRotation(Quaternion q) { transform.rotation = q; ++moves; }
    }
    public static class Time
    {
        public static float fixedDeltaTime = 0.02f;
    }
    public class MonoBehaviour : Behaviour { }
    public static class Debug
    {
        public static void Log(object message) { }
        public static void LogWarning(object message) { }
        public static void LogError(object message) { }
    }
    public struct Color
    {
        public float r, g, b, a;
        public Color(float r, float g, float b, float a = 1f) { this.r = r; this.g = g; this.b = b; this.a = a; }
        public static Color red { get { return new Color(1, 0, 0); } }
        public static Color green { get { return new Color(0, 1, 0); } }
        public static Color yellow { get { return new Color(1, 0.92f, 0.016f); } }
        public static Color white { get { return new Color(1, 1, 1); } }
    }
    public static class Gizmos
    {
        public static Color color;
        public static int lines;  // drawn so far, for the tests
        public static void DrawLine(Vector3 from, Vector3 to) { ++lines; }
    }
    public class GUIStyle { }
    public static class GUILayout
    {
        public static bool Button(string text) { return false; }
    }
    public class AddComponentMenu : System.Attribute { public AddComponentMenu(string menuName) { } }
    public class SerializeField : System.Attribute { }
    public class HideInInspector : System.Attribute { }
    public class HeaderAttribute : System.Attribute { public HeaderAttribute(string header) { } }
    public class TooltipAttribute : System.Attribute { public TooltipAttribute(string tooltip) { } }
    public class DisallowMultipleComponent : System.Attribute { }
    public interface ISerializationCallbackReceiver
    {
        void OnBeforeSerialize();
        void OnAfterDeserialize();
    }
}

namespace UnityEngine.Events
{
    public delegate void UnityAction<T0>(T0 arg0);
    public abstract class UnityEvent<T0>
    {
        private readonly System.Collections.Generic.List<UnityAction<T0>> listeners = new System.Collections.Generic.List<UnityAction<T0>>();
        public void AddListener(UnityAction<T0> call) { listeners.Add(call); }
        public void RemoveListener(UnityAction<T0> call) { listeners.Remove(call); }
        public void Invoke(T0 arg0) { foreach (UnityAction<T0> call in listeners.ToArray()) call(arg0); }
    }
}
