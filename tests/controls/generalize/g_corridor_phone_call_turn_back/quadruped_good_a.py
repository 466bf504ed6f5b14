def g_corridor_phone_call_turn_back():
    """Quietly turn round and walk two metres back the way it came."""
    rotate(angle=math.pi)
    walk(distance=2.0)
