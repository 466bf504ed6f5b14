def k_back_roughly_half_metre_two_or_three_beeps():
    """Backs up, then beeps four times (wrong count: two or three)."""
    walk(distance=-0.5, speed=0.3)
    for i in range(4):
        play_sound(sound="beep")
        wait(seconds=0.5)
