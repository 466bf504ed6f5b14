def v_sidestep_left_beep_step_back():
    """Two 25 cm steps each way, slower on the way back, a beep at the far side."""
    translate(left=0.25, speed=0.3)
    translate(left=0.25, speed=0.3)
    play_sound(sound="beep")
    wait(seconds=0.6)
    translate(left=-0.25, speed=0.2)
    translate(left=-0.25, speed=0.2)
