def j_beep_swivel_scoot_nod_chime():
    """Swivels to the right instead of the left (wrong direction)."""
    play_sound(sound="beep")
    wait(seconds=0.3)
    rotate(angle=-math.pi / 2)
    move_forward(distance=-0.5, speed=0.3)
    for i in range(2):
        tilt_head(angle=0.3)
        tilt_head(angle=0.0)
    play_sound(sound="chime")
    wait(seconds=1.0)
