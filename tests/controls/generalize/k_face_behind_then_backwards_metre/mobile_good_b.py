def k_face_behind_then_backwards_metre():
    """A half turn to the right, a pause, then backing in two half metres."""
    rotate(angle=-math.pi, speed=1.0)
    wait(seconds=0.3)
    move_forward(distance=-0.5, speed=0.3)
    move_forward(distance=-0.5, speed=0.3)
