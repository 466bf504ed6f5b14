def g_back_up_thirty_then_chime():
    """Step back 30 cm without turning, keep an eye on them until they have crossed, then chime."""
    translate(forward=-0.3, speed=0.25)
    for i in range(100):
        p = nearest_person()
        if p is None:
            break
        if p.y < -1.0:
            break
        wait(seconds=0.1)
    play_sound(sound="chime")
