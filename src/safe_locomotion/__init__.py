"""Python side of safe_locomotion: clients of its nodes, used by the tools in scripts/ and the rostests.
The generated messages, services and actions are safe_locomotion.msg and safe_locomotion.srv."""
