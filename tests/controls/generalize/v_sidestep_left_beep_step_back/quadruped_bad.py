def v_sidestep_left_beep_step_back():
    """Sidesteps to the right instead of the left."""
    translate(left=-0.5)
    play_sound(sound="beep")
    wait(seconds=0.4)
    translate(left=0.5)
