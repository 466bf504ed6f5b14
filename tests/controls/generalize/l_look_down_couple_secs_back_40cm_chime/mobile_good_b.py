def l_look_down_couple_secs_back_40cm_chime(hold: float = 2.5):
    """A gentler look down held a bit longer, a slow reverse, then the chime."""
    tilt_head(angle=0.35, speed=0.8)
    wait(seconds=hold)
    tilt_head(angle=0.0, speed=0.8)
    move_forward(distance=-0.4, speed=0.2)
    wait(seconds=0.3)
    play_sound(sound="chime")
