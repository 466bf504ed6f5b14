def g_corridor_phone_call_turn_back():
    """Turns round and leaves, but with a beep to say goodbye (wrong: it was not to disturb them)."""
    play_sound(sound="beep")
    rotate(angle=math.pi)
    walk(distance=2.0)
