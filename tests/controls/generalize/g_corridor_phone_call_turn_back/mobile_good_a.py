def g_corridor_phone_call_turn_back():
    """Quietly turn round and drive two metres back the way it came."""
    rotate(angle=math.pi)
    move_forward(distance=2.0)
