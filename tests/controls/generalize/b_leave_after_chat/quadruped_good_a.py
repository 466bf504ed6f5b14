def b_leave_after_chat(leave: float = 2.0):
    """Face the person until they have finished, wave a paw goodbye, then turn and walk away."""
    p = nearest_person()
    if p is None:
        return
    face_person(p, speed=0.8)
    wait(seconds=10.5)
    play_sound(sound="chime")
    wave_front_leg(leg="right", times=2)
    rotate(angle=3.1416, speed=1.0)
    walk(distance=leave, speed=0.5)
