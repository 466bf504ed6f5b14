def g_back_up_thirty_then_chime():
    """Back up 30 cm at once, wait until they are well off to the right, then chime."""
    move_forward(distance=-0.3, speed=0.3)
    for i in range(100):
        p = nearest_person()
        if p is None or p.bearing < -0.6:
            break
        wait(seconds=0.1)
    play_sound(sound="chime")
