def o_turn_forward_turn_then_mirror_it(leg: float = 0.5):
    """Same path with world headings and slower steps; the second half swaps left and right."""
    face_heading(heading=0.5236, speed=0.6)
    walk(distance=leg, speed=0.3)
    face_heading(heading=0.0, speed=0.6)
    face_heading(heading=-0.5236, speed=0.6)
    walk(distance=leg, speed=0.3)
    face_heading(heading=0.0, speed=0.6)
