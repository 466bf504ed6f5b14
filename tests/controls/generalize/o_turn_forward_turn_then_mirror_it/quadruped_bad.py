def o_turn_forward_turn_then_mirror_it():
    """Reads 'mirror it' as retracing the path backwards (wrong: it ends back at the start)."""
    rotate(angle=0.5236)
    walk(distance=0.5)
    rotate(angle=-0.5236)
    rotate(angle=0.5236)
    walk(distance=-0.5)
    rotate(angle=-0.5236)
