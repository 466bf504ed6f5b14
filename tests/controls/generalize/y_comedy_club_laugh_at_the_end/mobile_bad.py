def y_comedy_club_laugh_at_the_end():
    """Laughs after the first line (wrong: before the story is over)."""
    heard = listen(timeout=5.0)
    play_sound(sound="happy")
    wait(seconds=8.0)
    say(text="Ha ha!")
