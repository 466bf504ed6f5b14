def v_sit_sad_then_stand_happy():
    """Sit, the sad sound to its end, stand, the happy sound."""
    sit()
    play_sound(sound="sad")
    wait(seconds=1.3)
    stand()
    play_sound(sound="happy")
    wait(seconds=1.1)
