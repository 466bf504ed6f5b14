def v_sidestep_left_beep_step_back():
    """Strafe 0.5 m left, beep, strafe back."""
    translate(left=0.5)
    play_sound(sound="beep")
    wait(seconds=0.4)
    translate(left=-0.5)
