def j_beep_swivel_scoot_nod_chime():
    """The same steps, the backing in two halves and slower, deeper nods."""
    play_sound(sound="beep")
    rotate(angle=math.radians(90), speed=0.7)
    move_forward(distance=-0.25, speed=0.2)
    move_forward(distance=-0.25, speed=0.2)
    wait(seconds=0.3)
    tilt_head(angle=0.4, speed=1.0)
    tilt_head(angle=0.0, speed=1.0)
    tilt_head(angle=0.4, speed=1.0)
    tilt_head(angle=-0.05, speed=1.0)
    play_sound(sound="chime")
    wait(seconds=1.0)
