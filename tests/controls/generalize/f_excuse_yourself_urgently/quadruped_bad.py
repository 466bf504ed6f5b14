def f_excuse_yourself_urgently():
    """Turns and walks off at once without a word or sign (wrong: not politely)."""
    rotate(angle=math.pi)
    walk(distance=1.5)
