"""Local planners: pure curve maths that connect two poses (radius passed explicitly)."""
