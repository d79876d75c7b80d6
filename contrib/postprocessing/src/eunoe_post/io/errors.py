"""The one error type of the readers: a file that is not in the documented format."""


class FormatError(ValueError):
    """Raised with a message naming the file, what is wrong and what is expected."""
