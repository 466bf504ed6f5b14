def r_back_70_two_beeps_dark():
    """Backs up slowly in two steps, pauses, and beeps twice a second apart."""
    move_forward(distance=-0.35, speed=0.3)
    move_forward(distance=-0.35, speed=0.3)
    wait(seconds=0.5)
    for i in range(2):
        play_sound(sound="beep")
        wait(seconds=1.0)
