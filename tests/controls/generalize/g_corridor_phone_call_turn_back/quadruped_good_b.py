def g_corridor_phone_call_turn_back():
    """Back off a step first, then turn round to the right and walk back to behind the start point."""
    walk(distance=-0.3, speed=0.3)
    rotate(angle=-math.pi, speed=0.8)
    navigate_to(x=-1.5, y=0.0, speed=0.4)
